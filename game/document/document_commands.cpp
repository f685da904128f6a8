// spatial-sketch export / info: the document file from the command line.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>

#include "engine/cli/subcommand.h"
#include "engine/core/json_text.h"
#include "game/document/document_file.h"
#include "game/document/document_open.h"
#include "game/document/edit_script.h"
#include "game/document/editor.h"
#include "game/document/gltf_export.h"
#include "game/document/iges_export.h"
#include "game/document/journal.h"
#include "game/document/obj_export.h"

namespace spatial::document {
namespace {

int fail(const char* cmd, const std::string& message) {
  std::cerr << "spatial-sketch " << cmd << ": error: " << message << "\n";
  return cli::kExitFailure;
}

class ExportCommand final : public cli::Subcommand {
 public:
  void configure(CLI::App& app) override {
    app.add_option("DOC", doc_, "Document file")->required();
    app.add_option("--format", format_,
                   "iges, obj, gltf, or json (the document and its whole history as readable JSON: the format of "
                   "version 1, which every command also opens)")
        ->required()
        ->check(CLI::IsMember({"iges", "obj", "gltf", "json"}));
    app.add_option("--out", out_, "File to write")->required();
    app.add_option("--chord", chord_, "Tessellation tolerance for obj and gltf, mm")->check(CLI::Range(1e-4, 100.0));
  }
  int run() override {
    if (Status s = check_output_is_not_document(out_, doc_); !s) return fail("export", s.error().message);
    ecs::Registry reg;
    Document doc(reg);
    History history;
    auto loaded = load_document(doc_, doc, history);
    if (!loaded) return fail("export", loaded.error().message);
    for (const std::string& p : loaded->problems) std::cerr << "spatial-sketch export: warning: " << p << "\n";
    Result<std::string> text = make_error("");
    if (format_ == "json") {
      if (Status s = save_document(out_, doc, history, {.backups = 0}, loaded->unknown_fields); !s)
        return fail("export", s.error().message);
      std::printf("wrote %s (json, %ju bytes)\n", out_.c_str(), static_cast<std::uintmax_t>(std::filesystem::file_size(out_)));
      return cli::kExitOk;
    }
    if (format_ == "iges") {
      text = export_iges(doc, {.file_name = std::filesystem::path(out_).filename().string()});
    } else if (format_ == "obj") {
      text = export_obj(doc, chord_);
    } else {
      if (Status s = export_gltf(doc, out_, chord_); !s) return fail("export", s.error().message);
      std::printf("wrote %s (gltf)\n", out_.c_str());
      return cli::kExitOk;
    }
    if (!text) return fail("export", text.error().message);
    if (Status s = core::write_file_atomically(out_, *text, {.backups = 0}); !s)
      return fail("export", s.error().message);
    std::printf("wrote %s (%s, %zu bytes)\n", out_.c_str(), format_.c_str(), text->size());
    return cli::kExitOk;
  }

 private:
  std::string doc_, format_, out_;
  double chord_ = 0.1;
};

class InfoCommand final : public cli::Subcommand {
 public:
  void configure(CLI::App& app) override { app.add_option("DOC", doc_, "Document file")->required(); }
  int run() override {
    ecs::Registry reg;
    Document doc(reg);
    History history;
    auto loaded = load_document(doc_, doc, history);
    if (!loaded) return fail("info", loaded.error().message);
    std::map<std::string, int> kinds;
    std::printf("%s\n", doc_.c_str());
    std::printf("format: %s\n", loaded->database ? "an .ssk database (schema 1)"
                                                  : "version 1 (JSON; opening it to edit makes it a database)");
    std::printf("layers:\n");
    for (ObjectId id : doc.ids()) {
      const nlohmann::json o = *doc.get(id);
      ++kinds[o["kind"].get<std::string>()];
      if (o["kind"] == kLayer)
        std::printf("  %-20s %s%s%s\n", o["name"].get<std::string>().c_str(),
                    o["visible"].get<bool>() ? "visible" : "hidden", o["locked"].get<bool>() ? ", locked" : "",
                    doc.settings().active_layer == id ? ", active" : "");
    }
    std::printf("objects:");
    for (const auto& [k, n] : kinds) std::printf(" %s %d,", k.c_str(), n);
    std::printf("\nhistory: %zu commands, at step %llu, %zu branch tips\n", history.size(),
                static_cast<unsigned long long>(history.current()), history.branch_tips().size());
    for (NodeId tip : history.branch_tips())
      std::printf("  branch tip %llu (%s)%s\n", static_cast<unsigned long long>(tip), history.node(tip).command.c_str(),
                  history.node(tip).name.empty() ? "" : (" \"" + history.node(tip).name + "\"").c_str());
    for (const std::string& p : loaded->problems) std::printf("problem: %s\n", p.c_str());
    if (journal_has_records(doc_ + ".journal"))
      std::printf("unsaved work from a crash is waiting in %s.journal (spatial-sketch edit recovers it)\n",
                  doc_.c_str());
    return cli::kExitOk;
  }

 private:
  std::string doc_;
};

// Applies a list of commands to a document (created if missing) and saves it:
// [{"command": "curve.create", "params": {...}}, {"undo": 1}, ...].
class EditCommand final : public cli::Subcommand {
 public:
  void configure(CLI::App& app) override {
    app.add_option("DOC", doc_, "Document file (created if it does not exist)")->required();
    app.add_option("--commands", script_, "JSON list of {\"command\", \"params\"} (or {\"undo\": n}, {\"redo\": n})")
        ->required();
    app.add_flag("--discard-journal", discard_,
                 "Set unsaved work from a crash aside (DOC.journal.discarded) instead of recovering it");
  }

  int run() override {
    // The script first: a typo in it must not touch the document or its journal.
    auto text = core::read_text_file(script_);
    if (!text) return fail("edit", text.error().message);
    auto parsed = parse_edit_script(*text, "'" + script_ + "'");
    if (!parsed) return fail("edit", parsed.error().message);
    const nlohmann::json& script = *parsed;

    ecs::Registry reg;
    Document doc(reg);
    Editor editor(doc);
    std::unique_ptr<store::DocumentStore> database;
    bool made_here = false;  // no document was there: a failed script leaves none either
    std::error_code size_error;
    if (std::filesystem::exists(doc_) && std::filesystem::file_size(doc_, size_error) > 0 &&
        !store::is_store_file(doc_)) {
      // A document of version 1 (JSON): read, its journal's unsaved work recovered (or set
      // aside when asked), then migrated to a database (the original kept).
      auto loaded = load_document(doc_, doc, editor.history());
      if (!loaded) return fail("edit", loaded.error().message);
      for (const std::string& p : loaded->problems) std::cerr << "spatial-sketch edit: warning: " << p << "\n";
      const std::string journal_path = doc_ + ".journal";
      bool recovered = false;
      if (journal_has_records(journal_path)) {
        if (discard_) {
          auto aside = set_journal_aside(journal_path);
          if (!aside) return fail("edit", aside.error().message);
          std::printf("set the unsaved work aside in %s (not recovered)\n", aside->c_str());
        } else {
          auto r = recover_journal(journal_path, doc, editor.history());
          if (!r) return fail("edit", r.error().message);
          std::printf("recovered %d unsaved step(s) from %s%s\n", r->steps, journal_path.c_str(),
                      r->torn_tail ? " (its last, incomplete record was dropped)" : "");
          recovered = true;
        }
      }
      auto migrated = migrate_to_database(doc_, doc, editor.history(), loaded->unknown_fields);
      if (!migrated) return fail("edit", migrated.error().message);
      std::printf("%s was a document of version 1; it is now a database (the original is kept as %s)\n",
                  doc_.c_str(), migrated->original_kept.c_str());
      if (recovered)
        if (auto aside = set_journal_aside(journal_path))
          std::printf("the recovered journal is kept as %s\n", aside->c_str());
      database = std::move(migrated->store);
    } else {
      auto opened = open_database(doc_, doc, editor.history());
      if (!opened) return fail("edit", opened.error().message);
      for (const std::string& p : opened->problems) std::cerr << "spatial-sketch edit: warning: " << p << "\n";
      if (!opened->backup.empty())
        std::cerr << "spatial-sketch edit: warning: the damaged file was copied to " << opened->backup << "\n";
      database = std::move(opened->store);
      made_here = opened->created;
    }
    auto refuse = [&](const std::string& message) {
      if (made_here) {
        database.reset();
        std::error_code ec;
        for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(doc_ + suffix, ec);
      }
      return fail("edit", message + " (nothing of the script was saved; the document is as it was)");
    };
    // The script is one transaction: all of its steps, or (when one fails) none.
    std::vector<ObjectId> created;  // what the script's references ({"created": N}) name
    for (std::size_t k = 0; k < script.size(); ++k) {
      if (Status s = run_edit_step(editor, script[k], &created); !s)
        return refuse("step " + std::to_string(k + 1) + ": " + s.error().message);
    }
    if (Status s = database->sync(); !s) return refuse(s.error().message);
    std::printf("%s: %zu objects, %zu commands in the history\n", doc_.c_str(), doc.size(), editor.history().size());
    return cli::kExitOk;
  }

 private:
  std::string doc_, script_;
  bool discard_ = false;
};

}  // namespace
}  // namespace spatial::document

SPATIAL_REGISTER_SUBCOMMAND("spatial-sketch", "edit", "Apply a JSON list of document commands and save",
                            spatial::document::EditCommand)
SPATIAL_REGISTER_SUBCOMMAND("spatial-sketch", "export", "Export a document as IGES 5.3, OBJ or glTF 2.0",
                            spatial::document::ExportCommand)
SPATIAL_REGISTER_SUBCOMMAND("spatial-sketch", "info",
                            "Layers, object counts, history length and branches of a document",
                            spatial::document::InfoCommand)
