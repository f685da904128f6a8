#pragma once
// The journal: every executed command (its history node, with the delta) and
// every undo/redo/checkout is appended to FILE.journal and flushed to disk
// (fdatasync) before the editor goes on, so after a crash or a kill -9 the
// application recovers everything up to the last completed command: load
// FILE, then replay the journal. The first line names the document state it
// starts from (its hash and history size), so a journal is never replayed
// onto the wrong file. A torn last line (the crash hit mid-write) is ignored.
// Saving the document starts a fresh journal.
#include <string>

#include "engine/core/result.h"
#include "game/document/editor.h"

namespace spatial::document {

class Journal final : public CommandObserver {
 public:
  // Starts a journal for the document as it is now (truncating any old one).
  static Result<Journal> start(const std::string& path, const Document& doc, const History& history);
  Journal(Journal&& other) noexcept;
  Journal& operator=(Journal&& other) noexcept;
  ~Journal() override;

  void executed(const HistoryNode& node, bool merged) override;
  void moved(NodeId current) override;
  // The first write error since the journal started (the HUD shows it; the
  // document itself is unaffected).
  const std::string& error() const { return error_; }
  const std::string& path() const { return path_; }

 private:
  Journal(int fd, std::string path) : fd_(fd), path_(std::move(path)) {}
  void append(const std::string& line);
  int fd_ = -1;
  std::string path_;
  std::string error_;
};

struct Recovery {
  int commands = 0;        // records replayed
  bool torn_tail = false;  // the last line was incomplete (ignored)
};

// True when `path` holds records beyond its header (there is work to recover).
bool journal_has_records(const std::string& path);
// Replays the journal onto `doc` and `history`, which must be the state the
// journal started from (checked). Stops at the first unreadable line.
Result<Recovery> recover_journal(const std::string& path, Document& doc, History& history);

}  // namespace spatial::document
