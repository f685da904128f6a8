// Hostile documents (issue 19): nothing the loader accepts may be lost at the
// next save, and nothing it refuses may crash it.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "game/document/document_file.h"
#include "game/document/editor.h"

namespace spatial::document {
namespace {

using nlohmann::json;

json layer(ObjectId id, json name, json visible = true) {
  return {{"id", id}, {"kind", "layer"}, {"name", name}, {"visible", visible}, {"locked", false}};
}

json file_of(json objects, json next_id = 100) {
  return {{"format", "spatial-sketch-document"},
          {"version", 1},
          {"document", {{"next_id", next_id}, {"objects", objects}}}};
}

bool any_contains(const std::vector<std::string>& v, const std::string& needle) {
  for (const std::string& s : v)
    if (s.find(needle) != std::string::npos) return true;
  return false;
}

TEST(HostileDocument, TwoObjectsWithOneIdKeepTheFirstAndSaveBoth) {
  ecs::Registry reg;
  Document doc(reg);
  History history;
  auto report = load_document_text(file_of({layer(7, "first"), layer(7, "second")}).dump(), "dup.ssk", doc, history);
  ASSERT_TRUE(report) << report.error().message;
  EXPECT_TRUE(any_contains(report->problems, "objects[1]: id 7 is also used by objects[0]"));
  EXPECT_EQ((*doc.get(7))["name"], "first");
  // Nothing dropped at the next save: both are written back.
  const json saved = doc.to_json();
  ASSERT_EQ(saved["objects"].size(), 2u);
  EXPECT_EQ(saved["objects"][1]["name"], "second");
}

TEST(HostileDocument, ALayerFieldOfTheWrongTypeIsReported) {
  ecs::Registry reg;
  Document doc(reg);
  History history;
  auto report = load_document_text(file_of({layer(3, 42, "yes")}).dump(), "types.ssk", doc, history);
  ASSERT_TRUE(report) << report.error().message;
  EXPECT_TRUE(any_contains(report->problems, "(layer 3): \"name\" must be a string, not 42"));
  EXPECT_TRUE(any_contains(report->problems, "(layer 3): \"visible\" must be true or false, not \"yes\""));
}

TEST(HostileDocument, IdsBeyond2To53AreRefusedAndNextIdNeverWraps) {
  ecs::Registry reg;
  Document doc(reg);
  History history;
  auto report = load_document_text(file_of({layer(5, "a")}, json(18446744073709551615ull)).dump(), "ids.ssk", doc,
                                   history);
  ASSERT_TRUE(report) << report.error().message;
  EXPECT_TRUE(any_contains(report->problems, "next_id 18446744073709551615 is not an id"));
  EXPECT_EQ(doc.next_id(), 6u);
  Editor editor(doc, std::move(history));
  auto r = editor.execute("layer.create", {{"name", "new"}});
  ASSERT_TRUE(r) << r.error().message;  // not "id 0 is reserved"
  EXPECT_FALSE(doc.put(layer(kMaxObjectId + 1, "too far")));
  EXPECT_TRUE(doc.put(layer(kMaxObjectId, "last")));
}

TEST(HostileDocument, ARibbonWhoseCageDoesNotFitItsSamplesIsKeptAsideNotDrawn) {
  json samples = json::array(), widths = json::array(), cage = json::array();
  for (int k = 0; k < 4; ++k) {
    samples.push_back({k * 0.01, 10.0 * k, 0, 0, 1, 0, 0, 0});
    widths.push_back(5.0);
  }
  for (int k = 0; k < 5; ++k) cage.push_back({k, 0, 0});  // 5 points, not 2 x 4
  json ribbon = {{"id", 2}, {"kind", "ribbon"}, {"samples", samples}, {"widths_mm", widths}, {"cage", cage}};
  ecs::Registry reg;
  Document doc(reg);
  History history;
  auto report = load_document_text(file_of({ribbon}).dump(), "ribbon.ssk", doc, history);
  ASSERT_TRUE(report) << report.error().message;
  EXPECT_TRUE(any_contains(report->problems, "cage has 5 points; a ribbon of 4 samples has 2 x 4"));
  EXPECT_FALSE(doc.get(2));
  EXPECT_EQ(doc.to_json()["objects"].size(), 1u);  // kept, written back
  EXPECT_FALSE(doc.put(ribbon));                   // and no command can store one either
}

TEST(HostileDocument, DeepNestingIsRefusedWithAMessageNotAStackOverflow) {
  ecs::Registry reg;
  Document doc(reg);
  History history;
  for (const std::string& where : {std::string("document"), std::string("object"), std::string("history")}) {
    std::string deep = std::string(100000, '[') + std::string(100000, ']');
    json shell = file_of({layer(1, "a")});
    std::string text = shell.dump();
    const std::string marker = "\"zz\":0";
    if (where == "document") text = deep;
    if (where == "object") text.replace(text.find("\"locked\""), 0, "\"extra\":" + deep + ",");
    if (where == "history") text.replace(text.rfind('}'), 0, ",\"history\":{\"nodes\":" + deep + "}");
    auto report = load_document_text(text, "deep.ssk", doc, history);
    ASSERT_FALSE(report) << where;
    EXPECT_NE(report.error().message.find("deeper than"), std::string::npos) << report.error().message;
    EXPECT_NE(report.error().message.find("line 1, column"), std::string::npos) << report.error().message;
    (void)marker;
  }
}

TEST(HostileDocument, NoOutputMayReplaceTheDocumentOrItsCompanions) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("outputs_" + std::to_string(::getpid()));
  fs::create_directories(dir / "sub");
  const std::string doc = (dir / "car.ssk").string();
  std::ofstream(doc) << "{}";
  fs::create_symlink(doc, dir / "link.ssk");
  fs::create_hard_link(doc, dir / "hard.ssk");
  for (const std::string& out :
       {doc, (dir / "link.ssk").string(), (dir / "hard.ssk").string(), (dir / "sub" / ".." / "car.ssk").string(),
        doc + ".journal", doc + ".journal.discarded", doc + ".journal.discarded.3", doc + ".log", doc + ".bak1",
        doc + ".bak12", doc + ".tmp"}) {
    Status s = check_output_is_not_document(out, doc);
    EXPECT_FALSE(s) << out;
    if (!s) {
      EXPECT_NE(s.error().message.find("choose another output file"), std::string::npos);
    }
  }
  for (const std::string& out : {doc + ".obj", (dir / "car.obj").string(), (dir / "sub" / "car.ssk").string(),
                                 doc + ".journal.png", (dir / "car.ssk.bak").string()})
    EXPECT_TRUE(check_output_is_not_document(out, doc)) << out;
  // Opened through a hard link, the document's journal is still its own; and another document's
  // companions, another document and a journal are never written over either.
  std::ofstream(dir / "other.ssk") << "{}";
  std::ofstream(dir / "j.txt") << "{\"base_current\":0,\"base_hash\":1,\"base_nodes\":0,\"journal\":\"spatial-sketch\"}\n";
  for (const std::string& out : {doc + ".journal", doc + ".bak2", (dir / "other.ssk.journal").string(),
                                 (dir / "other.ssk").string(), (dir / "j.txt").string()})
    EXPECT_FALSE(check_output_is_not_document(out, (dir / "hard.ssk").string())) << out;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace spatial::document
