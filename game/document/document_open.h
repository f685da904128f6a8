#pragma once
// Opening a document to edit it: whatever is at the path becomes an .ssk
// database that follows the editor command by command (store/document_store.h).
//
//   - nothing there (or an empty file): a new, empty database;
//   - an .ssk database: opened; when parts of it were damaged (and left out),
//     the file is first copied to PATH.bak1 (older backups shift to .bak2,
//     .bak3), then rewritten from what could be read, so the next command
//     has a consistent file to go into;
//   - a document of version 1 (JSON): read (with its journal's unsaved work,
//     recovered by the caller before migrate_to_database), then the original
//     is kept as PATH.v1.json (never written over: .v1.2.json, ...) and the
//     database takes its place.
//
// Read-only users (info, render, export) call load_document (document_file.h),
// which reads either format and changes nothing.
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/core/result.h"
#include "game/document/document.h"
#include "game/document/history.h"
#include "game/document/store/document_store.h"

namespace spatial::document {

struct OpenedDocument {
  std::unique_ptr<store::DocumentStore> store;
  std::vector<std::string> problems;                         // damaged parts left out (the backup holds them)
  nlohmann::json unknown_fields = nlohmann::json::object();  // the file's other top-level fields
  bool created = false;                                      // there was no file: a new document
  std::string original_kept;                                 // a version 1 file migrated: where it went
  std::string backup;                                        // a damaged database: the copy made first
};

// An .ssk database or nothing at `path` (a version 1 file is refused: the
// caller reads it with load_document, recovers its journal, then calls
// migrate_to_database). `doc` and `history` receive what the file holds.
Result<OpenedDocument> open_database(const std::string& path, Document& doc, History& history);

// `doc` and `history` came from the version 1 file at `path` (and its
// journal): the file is kept as PATH.v1.json and a database written at `path`
// (complete beside the original before the original moves), which `doc` and
// `history` are then read back from.
Result<OpenedDocument> migrate_to_database(const std::string& path, Document& doc, History& history,
                                           const nlohmann::json& unknown_fields);

// Writes a complete new database at `path` (written beside it, then renamed
// over it: `path` is always the whole old or the whole new document).
Status write_database(const std::string& path, const Document& doc, const History& history,
                      const nlohmann::json& unknown_fields = nlohmann::json::object());

// PATH.bak1 becomes a copy of the database now (SQLite's online backup); the
// older ones shift to .bak2 and .bak3 (the oldest is dropped).
Status rotate_backups(store::DocumentStore& store, int keep = 3);

}  // namespace spatial::document
