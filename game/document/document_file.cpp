#include "game/document/document_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace spatial::document {

using nlohmann::json;

namespace {

std::string folder_of(const std::string& path) {
  const std::filesystem::path p(path);
  return p.has_parent_path() ? p.parent_path().string() : ".";
}

Status fsync_folder(const std::string& folder) {
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd < 0) return make_error("cannot open the folder '" + folder + "': " + std::strerror(errno));
  const int rc = ::fsync(fd);
  ::close(fd);
  if (rc != 0) return make_error("cannot sync the folder '" + folder + "': " + std::strerror(errno));
  return {};
}

}  // namespace

Status write_atomically(const std::string& path, std::string_view bytes, const SaveOptions& options) {
  const std::string tmp = path + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return make_error("cannot write '" + tmp + "': " + std::strerror(errno));
  std::size_t done = 0;
  while (done < bytes.size()) {
    const long n = options.write_fn ? options.write_fn(fd, bytes.data() + done, bytes.size() - done)
                                    : static_cast<long>(::write(fd, bytes.data() + done, bytes.size() - done));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::string why = n < 0 ? std::strerror(errno) : "nothing written";
      ::close(fd);
      ::unlink(tmp.c_str());
      return make_error("cannot write '" + path + "': " + why + " (the previous version is untouched)");
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) {
    const std::string why = std::strerror(errno);
    ::close(fd);
    ::unlink(tmp.c_str());
    return make_error("cannot write '" + path + "': " + why + " (the previous version is untouched)");
  }
  ::close(fd);
  // Keep the previous version: FILE.bak1 .. FILE.bakN, newest first. A hard
  // link keeps FILE in place until the rename below replaces it atomically.
  if (options.backups > 0 && std::filesystem::exists(path)) {
    std::error_code ec;
    std::filesystem::remove(path + ".bak" + std::to_string(options.backups), ec);
    for (int k = options.backups - 1; k >= 1; --k)
      std::filesystem::rename(path + ".bak" + std::to_string(k), path + ".bak" + std::to_string(k + 1), ec);
    if (::link(path.c_str(), (path + ".bak1").c_str()) != 0) std::filesystem::copy_file(path, path + ".bak1", ec);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    ::unlink(tmp.c_str());
    return make_error("cannot replace '" + path + "': " + why + " (the previous version is untouched)");
  }
  return fsync_folder(folder_of(path));
}

Status save_document(const std::string& path, const Document& doc, const History& history, const SaveOptions& options,
                     const json& unknown_fields) {
  json file = unknown_fields.is_object() ? unknown_fields : json::object();
  file["format"] = "spatial-sketch-document";
  file["version"] = kFileVersion;
  file["document"] = doc.to_json();
  file["history"] = history.to_json();
  return write_atomically(path, file.dump() + "\n", options);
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
