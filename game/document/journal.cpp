#include "game/document/journal.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <optional>

#include "engine/core/json_text.h"

namespace spatial::document {

using nlohmann::json;

namespace {

// Version 2: every line ends in a tab and the FNV-1a 64 checksum of the text
// before it (16 hex digits), so a byte changed anywhere in a line (a digit in
// a coordinate, a letter in a name: still valid JSON) is found. Version 1
// journals (no checksums) are still read.
constexpr int kJournalVersion = 2;

std::string checksum_of(std::string_view text) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

}  // namespace

Result<Journal> Journal::start(const std::string& path, const Document& doc, const History& history) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) return make_error("cannot write the journal '" + path + "': " + std::strerror(errno));
  Journal j(fd, path);
  j.append(json{{"journal", "spatial-sketch"},
                {"version", kJournalVersion},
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
  const std::string bytes = line + "\t" + checksum_of(line) + "\n";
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

// Journals written before names were journaled have no "name" records; a
// version that does not know them skips them (Recovery::skipped).
void Journal::named(NodeId node, const std::string& name) {
  append(json{{"op", "name"}, {"node", node}, {"name", name}}.dump());
}

Result<Journal> Journal::resume(const std::string& path, const Recovery& recovery) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd < 0) return make_error("cannot reopen the journal '" + path + "': " + std::strerror(errno));
  Journal j(fd, path);
  // Cut off the torn tail the recovery dropped, so the next record starts on a line of its own.
  if (::ftruncate(fd, static_cast<off_t>(recovery.intact_bytes)) != 0 || ::fdatasync(fd) != 0)
    return make_error("cannot trim the journal '" + path + "': " + std::strerror(errno));
  return j;
}

namespace {

struct Line {
  std::string text;
  std::size_t end = 0;  // offset just after its newline
};

// The complete lines of the file; `torn` when the last one has no newline.
Result<std::vector<Line>> lines_of(const std::string& path, bool& torn) {
  auto text = core::read_text_file(path);
  if (!text) return text.error();
  std::vector<Line> out;
  std::size_t pos = 0;
  while (pos < text->size()) {
    const std::size_t end = text->find('\n', pos);
    if (end == std::string::npos) {
      torn = true;  // no newline: the write was cut short
      break;
    }
    out.push_back({text->substr(pos, end - pos), end + 1});
    pos = end + 1;
  }
  return out;
}

std::string line_name(const std::string& path, std::size_t index) {
  return "journal line " + std::to_string(index + 1) + " of '" + path + "'";
}

// One line's JSON; with `checked`, its checksum must match first.
Result<json> read_line(const std::string& line, const std::string& name, bool checked) {
  std::string_view body = line;
  if (checked) {
    const std::size_t tab = line.rfind('\t');
    if (tab == std::string::npos || line.size() - tab - 1 != 16) return make_error(name + " has no checksum");
    body = std::string_view(line).substr(0, tab);
    if (line.compare(tab + 1, 16, checksum_of(body)) != 0)
      return make_error(name + " does not match its checksum (it was changed after it was written)");
  }
  return core::parse_json_text(body, name);
}

// A record's shape, checked before anything is replayed: "" when fine.
std::string record_problem(const json& rec) {
  if (!rec.is_object()) return "is not a JSON object";
  const auto op = rec.find("op");
  if (op == rec.end() || !op->is_string()) return "has no \"op\"";
  if (*op == "exec" || *op == "merge") {
    if (!rec.contains("node") || !rec["node"].is_object()) return "has no \"node\" object";
  } else if (*op == "move") {
    if (!rec.contains("current") || !rec["current"].is_number_unsigned()) return "has no \"current\" node number";
  } else if (*op == "name") {
    if (!rec.contains("node") || !rec["node"].is_number_unsigned()) return "has no \"node\" number";
    if (!rec.contains("name") || !rec["name"].is_string()) return "has no \"name\" text";
  }
  return "";
}

}  // namespace

bool journal_has_records(const std::string& path) {
  bool torn = false;
  auto lines = lines_of(path, torn);
  return lines && lines->size() > 1;
}

Result<Recovery> recover_journal(const std::string& path, Document& doc, History& history) {
  Recovery r;
  auto read = lines_of(path, r.torn_tail);
  if (!read) return make_error("cannot read the journal: " + read.error().message);
  const std::vector<Line>& lines = *read;
  if (lines.empty()) return r;
  // A version 2 header carries its checksum; a version 1 header has none.
  bool checked = true;
  auto header = read_line(lines[0].text, line_name(path, 0), true);
  if (!header) {
    checked = false;
    header = read_line(lines[0].text, line_name(path, 0), false);
    if (header && header->is_object() && header->value("version", json()) != 1)
      return make_error("the journal '" + path +
                        "' has a damaged header (its checksum does not match); nothing was recovered");
  }
  if (!header || !header->is_object())
    return make_error("the journal '" + path + "' has a damaged header; nothing was recovered");
  if (header->value("journal", json()) != "spatial-sketch")
    return make_error("'" + path + "' is not a Spatial Sketch journal");
  const auto number = [&](const char* key) -> std::optional<std::uint64_t> {
    auto it = header->find(key);
    if (it == header->end() || !it->is_number_unsigned()) return std::nullopt;
    return it->get<std::uint64_t>();
  };
  const auto base_hash = number("base_hash"), base_nodes = number("base_nodes"), base_current = number("base_current");
  if (!base_hash || !base_nodes || !base_current)
    return make_error("the journal '" + path + "' has a damaged header (no base_hash, base_nodes or base_current)");
  if (*base_hash != doc.hash() || *base_nodes != history.size())
    return make_error("the journal '" + path +
                      "' does not belong to this version of the document (it was saved since?)");

  // Read and check every record first: damage with intact records after it
  // is not a torn tail, and nothing is replayed.
  std::vector<json> records;
  r.intact_bytes = lines[0].end;
  for (std::size_t k = 1; k < lines.size(); ++k) {
    auto rec = read_line(lines[k].text, line_name(path, k), checked);
    std::string problem = rec ? record_problem(*rec) : rec.error().message;
    if (problem.empty()) {
      records.push_back(std::move(*rec));
      r.intact_bytes = lines[k].end;
      continue;
    }
    std::size_t intact_after = 0;
    for (std::size_t m = k + 1; m < lines.size(); ++m)
      if (auto later = read_line(lines[m].text, line_name(path, m), checked); later && record_problem(*later).empty())
        ++intact_after;
    // A crash can only tear the last write, and a torn write has no newline
    // (lines_of() drops it as torn_tail). A complete line that does not read
    // is damage wherever it is.
    if (rec) problem = line_name(path, k) + " " + problem;
    const std::string after =
        intact_after > 0 ? ", and " + std::to_string(intact_after) + " intact record(s) follow it" : "";
    return make_error(problem + after +
                      ": this is damage, not a torn end. Nothing was recovered "
                      "and the journal is left as it is: repair or delete line " +
                      std::to_string(k + 1) + " by hand, or start with --discard-journal to set it aside");
  }

  if (history.current() != *base_current)
    if (Status s = history.checkout(doc, *base_current); !s)
      return make_error("the journal '" + path + "' starts at step " + std::to_string(*base_current) + ": " +
                        s.error().message);
  for (std::size_t k = 0; k < records.size(); ++k) {
    const json& rec = records[k];
    const std::string where = line_name(path, k + 1);
    try {
      const std::string op = rec["op"].get<std::string>();
      if (op == "exec" || op == "merge") {
        auto node = History::node_from_json(rec["node"]);
        if (!node) return make_error(where + ": " + node.error().message);
        if (Status s = history.adopt(doc, *node); !s) return make_error(where + ": " + s.error().message);
        if (op == "exec") ++r.steps;
      } else if (op == "move") {
        if (Status s = history.checkout(doc, rec["current"].get<NodeId>()); !s)
          return make_error(where + ": " + s.error().message);
        ++r.steps;
      } else if (op == "name") {
        if (Status s = history.name(rec["node"].get<NodeId>(), rec["name"].get<std::string>()); !s)
          return make_error(where + ": " + s.error().message);
        ++r.steps;
      } else {
        ++r.skipped;  // a record kind from a newer version: skipped
        continue;
      }
    } catch (const json::exception& e) {
      return make_error(where + ": " + e.what());
    }
    ++r.commands;
  }
  return r;
}

std::string journal_line_checksum(std::string_view text) { return checksum_of(text); }

Result<std::string> set_journal_aside(const std::string& path) {
  std::string aside = path + ".discarded";
  std::error_code ec;
  for (int n = 2; std::filesystem::exists(aside, ec); ++n) aside = path + ".discarded." + std::to_string(n);
  std::filesystem::rename(path, aside, ec);
  if (ec) return make_error("cannot move " + path + " aside: " + ec.message());
  return aside;
}

}  // namespace spatial::document
