#pragma once
// The document file: the document and its whole history, versioned JSON.
//   {"format":"spatial-sketch-document","version":1,"document":{...},"history":{...}}
// Saving is atomic: the bytes go to FILE.tmp (written and fsync'ed), the
// previous version is kept as FILE.bak1 (older ones shift to .bak2, .bak3),
// FILE.tmp is renamed over FILE and the folder is fsync'ed, so FILE is always
// the complete old or the complete new version, whatever happens when.
// Loading tolerates fields and object kinds from newer versions (kept and
// written back) and reports damaged parts without losing the rest.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/core/atomic_file.h"
#include "engine/core/result.h"
#include "game/document/document.h"
#include "game/document/history.h"

namespace spatial::document {

inline constexpr int kFileVersion = 1;

using SaveOptions = core::AtomicWriteOptions;  // 3 backups by default

Status save_document(const std::string& path, const Document& doc, const History& history,
                     const SaveOptions& options = {}, const nlohmann::json& unknown_fields = nlohmann::json::object());

struct LoadReport {
  std::vector<std::string> problems;                         // damaged parts (the rest was loaded)
  nlohmann::json unknown_fields = nlohmann::json::object();  // top-level fields of newer versions
  int version = kFileVersion;
  bool database = false;  // an .ssk database (store/document_store.h); else the JSON of version 1
};
// Either format: an .ssk database (read, and closed again) or the JSON of version 1.
Result<LoadReport> load_document(const std::string& path, Document& doc, History& history);
Result<LoadReport> load_document_text(std::string_view text, const std::string& name, Document& doc, History& history);

// The files that belong to document `doc`: the document itself, its journal
// (and the journals set aside), its log, its backups and its save's temporary.
// An error when `out` is one of them (by name, through any path or symbolic
// link, or as a hard link of the document): exports, renders and recordings
// refuse such an output before doing anything, so they can never replace the
// design with an OBJ or a PNG.
Status check_output_is_not_document(const std::string& out, const std::string& doc);

}  // namespace spatial::document
