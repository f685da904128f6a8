#include "game/document/document_file.h"

#include "engine/core/json_text.h"
#include "game/document/store/document_store.h"

#include <cstdio>
#include <filesystem>
#include <regex>
#include <fstream>
#include <sstream>

namespace spatial::document {

using nlohmann::json;

Status save_document(const std::string& path, const Document& doc, const History& history, const SaveOptions& options,
                     const json& unknown_fields) {
  json file = unknown_fields.is_object() ? unknown_fields : json::object();
  file["format"] = "spatial-sketch-document";
  file["version"] = kFileVersion;
  file["document"] = doc.to_json();
  file["history"] = history.to_json();
  return core::write_file_atomically(path, file.dump() + "\n", options);
}

namespace {
Result<LoadReport> load_parsed(const json& file, const std::string& name, Document& doc, History& history);
}  // namespace

Result<LoadReport> load_document_text(std::string_view text, const std::string& name, Document& doc, History& history) {
  auto parsed = core::parse_json_text(text, "'" + name + "'");
  if (!parsed) return make_error(parsed.error().message + "; it is not a readable document");
  const json& file = *parsed;
  try {
    return load_parsed(file, name, doc, history);
  } catch (const json::exception& e) {
    // A field of the wrong type somewhere the checks above did not look.
    return make_error("'" + name + "' is damaged (" + std::string(e.what()) + ")");
  }
}

namespace {
Result<LoadReport> load_parsed(const json& file, const std::string& name, Document& doc, History& history) {
  if (!file.is_object() || !file.contains("format") || file["format"] != "spatial-sketch-document")
    return make_error("'" + name + "' is not a Spatial Sketch document");
  LoadReport report;
  report.version = file.contains("version") && file["version"].is_number_integer() ? file["version"].get<int>() : 0;
  if (report.version > kFileVersion)
    report.problems.push_back("written by a newer version (" + std::to_string(report.version) +
                              "); parts this version does not know are kept as they are");
  if (!file.contains("document")) return make_error("'" + name + "' has no document");
  if (Status s = doc.from_json(file["document"], &report.problems); !s)
    return make_error(name + ": " + s.error().message);
  History loaded;
  if (file.contains("history")) {
    auto h = History::from_json(file["history"]);
    if (h) {
      loaded = std::move(*h);
    } else {
      report.problems.push_back(h.error().message + "; the document is loaded without its history");
    }
  }
  history = std::move(loaded);
  for (auto it = file.begin(); it != file.end(); ++it)
    if (it.key() != "format" && it.key() != "version" && it.key() != "document" && it.key() != "history")
      report.unknown_fields[it.key()] = it.value();
  return report;
}
}  // namespace

Status check_output_is_not_document(const std::string& out, const std::string& doc) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const auto same_file = [&](const fs::path& a, const fs::path& b) {
    const fs::path ca = fs::weakly_canonical(fs::absolute(a, ec), ec), cb = fs::weakly_canonical(fs::absolute(b, ec), ec);
    return ca == cb || (fs::exists(a, ec) && fs::exists(b, ec) && fs::equivalent(a, b, ec));
  };
  if (same_file(out, doc))
    return make_error("'" + out + "' is the document '" + doc + "' itself; choose another output file");
  // A companion's name: DOC.journal, DOC.journal.discarded[.N], DOC.log, DOC.bakN, DOC.tmp. It belongs to
  // the document DOC whatever name the document was opened by (a hard link's own name gives other
  // companion names), and to any other document of that name: never written over.
  static const std::regex companion(
      R"((.+)(?:\.(journal(\.discarded(\.[0-9]+)?)?|log|bak[0-9]+|tmp|v1(\.[0-9]+)?\.json)|-(wal|shm)))");
  const fs::path out_path = fs::absolute(out, ec);
  std::smatch m;
  const std::string name = out_path.filename().string();
  if (std::regex_match(name, m, companion)) {
    const fs::path base = out_path.parent_path() / m[1].str();
    const std::string kind = m[2].str().rfind("journal", 0) == 0 ? "journal"
                             : m[2].str() == "log"              ? "log"
                             : m[2].str() == "tmp"              ? "save in progress"
                             : m[2].str().rfind("v1", 0) == 0   ? "original before it became a database"
                             : m[6].matched                      ? "database log"
                                                                : "backup";
    if (same_file(base, doc))
      return make_error("'" + out + "' belongs to the document '" + doc + "' (its " + kind +
                        "); choose another output file");
    if (fs::exists(base, ec))
      return make_error("'" + out + "' belongs to the document '" + base.string() + "' (its " + kind +
                        "); choose another output file");
  }
  // Any other document (.ssk) or journal: an export is never wanted over one.
  if (fs::is_regular_file(out, ec)) {
    if (out_path.extension() == ".ssk" || store::is_store_file(out))
      return make_error("'" + out + "' is a Spatial Sketch document; choose another output file");
    std::ifstream in(out, std::ios::binary);
    std::string head(128, '\0');
    in.read(head.data(), static_cast<std::streamsize>(head.size()));
    head.resize(static_cast<std::size_t>(in.gcount()));
    if (head.find("\"journal\":\"spatial-sketch\"") != std::string::npos)
      return make_error("'" + out + "' is a Spatial Sketch journal; choose another output file");
  }
  return {};
}

Result<LoadReport> load_document(const std::string& path, Document& doc, History& history) {
  if (store::is_store_file(path)) {  // an .ssk database: read, then closed again
    store::StoreLoad load;
    auto opened = store::DocumentStore::open(path, doc, history, &load);
    if (!opened) return opened.error();
    LoadReport report;
    report.problems = std::move(load.problems);
    report.unknown_fields = std::move(load.unknown_fields);
    report.version = store::kSchemaVersion;
    report.database = true;
    return report;
  }
  auto text = core::read_text_file(path);
  if (!text) return text.error();
  return load_document_text(*text, path, doc, history);
}

}  // namespace spatial::document
