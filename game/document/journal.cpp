#include "game/document/journal.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

namespace spatial::document {

using nlohmann::json;

Result<Journal> Journal::start(const std::string& path, const Document& doc, const History& history) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) return make_error("cannot write the journal '" + path + "': " + std::strerror(errno));
  Journal j(fd, path);
  j.append(json{{"journal", "spatial-sketch"},
                {"version", 1},
                {"base_hash", doc.hash()},
                {"base_nodes", history.size()},
                {"base_current", history.current()}}
               .dump());
  if (!j.error_.empty()) return make_error(j.error_);
  return j;
}

Journal::Journal(Journal&& o) noexcept : fd_(o.fd_), path_(std::move(o.path_)), error_(std::move(o.error_)) {
  o.fd_ = -1;
}
Journal& Journal::operator=(Journal&& o) noexcept {
  if (this != &o) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = o.fd_, path_ = std::move(o.path_), error_ = std::move(o.error_);
    o.fd_ = -1;
  }
  return *this;
}
Journal::~Journal() {
  if (fd_ >= 0) ::close(fd_);
}

void Journal::append(const std::string& line) {
  const std::string bytes = line + "\n";
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      if (error_.empty()) error_ = "cannot write the journal '" + path_ + "': " + std::strerror(errno);
      return;
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fdatasync(fd_) != 0 && error_.empty())
    error_ = "cannot flush the journal '" + path_ + "': " + std::strerror(errno);
}

void Journal::executed(const HistoryNode& node, bool merged) {
  append(json{{"op", merged ? "merge" : "exec"}, {"node", History::node_to_json(node)}}.dump());
}

void Journal::moved(NodeId current) { append(json{{"op", "move"}, {"current", current}}.dump()); }

namespace {
std::vector<std::string> lines_of(const std::string& path, bool& torn) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  std::vector<std::string> out;
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) {
      torn = true;  // no newline: the write was cut short
      break;
    }
    out.push_back(text.substr(pos, end - pos));
    pos = end + 1;
  }
  return out;
}
}  // namespace

bool journal_has_records(const std::string& path) {
  bool torn = false;
  return lines_of(path, torn).size() > 1;
}

Result<Recovery> recover_journal(const std::string& path, Document& doc, History& history) {
  Recovery r;
  std::ifstream probe(path);
  if (!probe) return make_error("cannot open the journal '" + path + "'");
  const std::vector<std::string> lines = lines_of(path, r.torn_tail);
  if (lines.empty()) return r;
  json header;
  try {
    header = json::parse(lines[0]);
  } catch (const json::exception&) {
    return make_error("the journal '" + path + "' has a damaged header; nothing was recovered");
  }
  if (header.value("journal", "") != "spatial-sketch")
    return make_error("'" + path + "' is not a Spatial Sketch journal");
  if (header.value("base_hash", std::uint64_t{0}) != doc.hash() ||
      header.value("base_nodes", std::size_t{0}) != history.size())
    return make_error("the journal '" + path +
                      "' does not belong to this version of the document (it was saved since?)");
  if (history.current() != header.value("base_current", NodeId{0}))
    if (Status s = history.checkout(doc, header["base_current"].get<NodeId>()); !s) return s.error();
  for (std::size_t k = 1; k < lines.size(); ++k) {
    json rec;
    try {
      rec = json::parse(lines[k]);
    } catch (const json::exception&) {
      r.torn_tail = true;  // a damaged record ends the replay; everything before it is kept
      break;
    }
    const std::string op = rec.value("op", "");
    if (op == "exec" || op == "merge") {
      auto node = History::node_from_json(rec["node"]);
      if (!node) return make_error("journal line " + std::to_string(k + 1) + ": " + node.error().message);
      if (Status s = history.adopt(doc, *node); !s)
        return make_error("journal line " + std::to_string(k + 1) + ": " + s.error().message);
    } else if (op == "move") {
      if (Status s = history.checkout(doc, rec.value("current", NodeId{0})); !s)
        return make_error("journal line " + std::to_string(k + 1) + ": " + s.error().message);
    } else {
      continue;  // a record kind from a newer version: skipped
    }
    ++r.commands;
  }
  return r;
}

}  // namespace spatial::document
