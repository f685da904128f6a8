#include "game/document/document_file.h"

#include "engine/core/json_text.h"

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
  const fs::path out_path = fs::weakly_canonical(fs::absolute(out, ec), ec);
  const fs::path doc_path = fs::weakly_canonical(fs::absolute(doc, ec), ec);
  if (out_path == doc_path || (fs::exists(out, ec) && fs::exists(doc, ec) && fs::equivalent(out, doc, ec)))
    return make_error("'" + out + "' is the document '" + doc + "' itself; choose another output file");
  if (out_path.parent_path() != doc_path.parent_path()) return {};
  const std::string name = out_path.filename().string(), base = doc_path.filename().string();
  if (name.size() <= base.size() || name.compare(0, base.size(), base) != 0) return {};
  static const std::regex companion(R"(\.(journal(\.discarded(\.[0-9]+)?)?|log|bak[0-9]+|tmp))");
  const std::string suffix = name.substr(base.size());
  if (std::regex_match(suffix, companion))
    return make_error("'" + out + "' belongs to the document '" + doc + "' (its " +
                      (suffix.rfind(".journal", 0) == 0 ? "journal"
                       : suffix == ".log"               ? "log"
                       : suffix == ".tmp"               ? "save in progress"
                                                        : "backup") +
                      "); choose another output file");
  return {};
}

Result<LoadReport> load_document(const std::string& path, Document& doc, History& history) {
  auto text = core::read_text_file(path);
  if (!text) return text.error();
  return load_document_text(*text, path, doc, history);
}

}  // namespace spatial::document
