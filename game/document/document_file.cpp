#include "game/document/document_file.h"

#include <cstdio>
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
  json file;
  try {
    file = json::parse(text);
  } catch (const json::exception& e) {
    return make_error("'" + name + "' is not a readable document (" + std::string(e.what()) + ")");
  }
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

Result<LoadReport> load_document(const std::string& path, Document& doc, History& history) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return make_error("cannot open '" + path + "'");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return load_document_text(buffer.str(), path, doc, history);
}

}  // namespace spatial::document
