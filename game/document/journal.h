#pragma once
// The journal: every executed command (its history node, with the delta) and
// every undo/redo/checkout (a "move" record) and every name given to a
// history node (a "name" record) is appended to FILE.journal and flushed to disk
// (fdatasync) before the editor goes on, so after a crash or a kill -9 the
// application recovers everything up to the last completed command: load
// FILE, then replay the journal. The first line names the document state it
// starts from (its hash and history size), so a journal is never replayed
// onto the wrong file. Saving the document starts a fresh journal.
//
// Damage: only the end of a journal can be torn by a crash (every record is
// one write, flushed before the next). So a last line that is incomplete or
// unreadable is dropped and reported (Recovery::torn_tail), but a damaged line
// with intact records after it stops the recovery with an error naming the
// line: nothing is recovered and the journal is left untouched, to be repaired
// by hand or set aside (set_journal_aside, `--discard-journal`).
//
// Recovered work is never put at risk by what follows: after a recovery the
// journal is resumed (appended to), not restarted, until the document is
// saved; so a session or an `edit` that fails after recovering leaves the
// recovered steps, and any it added, in the journal for the next start.
#include <string>

#include "engine/core/result.h"
#include "game/document/editor.h"

namespace spatial::document {

struct Recovery {
  int commands = 0;  // records replayed
  int steps = 0;     // the designer's steps among them (a merged drag is one step; undo/redo/checkout and names count)
  bool torn_tail = false;        // the last line was incomplete or unreadable (dropped)
  int skipped = 0;               // records of a kind this version does not know (from a newer one)
  std::size_t intact_bytes = 0;  // the journal's length up to the end of its last intact record
};

class Journal final : public CommandObserver {
 public:
  // Starts a journal for the document as it is now (truncating any old one).
  static Result<Journal> start(const std::string& path, const Document& doc, const History& history);
  // Goes on appending to a journal that recover_journal() has just replayed:
  // the torn tail it dropped (if any) is cut off first, so new records follow
  // the last intact one.
  static Result<Journal> resume(const std::string& path, const Recovery& recovery);
  Journal(Journal&& other) noexcept;
  Journal& operator=(Journal&& other) noexcept;
  ~Journal() override;

  void executed(const HistoryNode& node, bool merged) override;
  void moved(NodeId current) override;
  void named(NodeId node, const std::string& name) override;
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

// True when `path` holds records beyond its header (there is work to recover).
bool journal_has_records(const std::string& path);
// Replays the journal onto `doc` and `history`, which must be the state the
// journal started from (checked). Every line is read and checked before
// anything is replayed; on an error (a damaged line followed by intact ones,
// the wrong base, a record that does not apply) the message names the line,
// and `doc` and `history` must not be saved: the caller stops.
Result<Recovery> recover_journal(const std::string& path, Document& doc, History& history);

// The checksum a version 2 journal line carries after its tab (16 hex
// digits of FNV-1a 64 of the text before the tab). For tools and the fuzzer.
std::string journal_line_checksum(std::string_view text);

// Moves the journal aside to PATH.discarded (or .discarded.2, ...: never
// overwriting an older one) and returns where it went. The work in it can
// still be recovered by hand.
Result<std::string> set_journal_aside(const std::string& path);

}  // namespace spatial::document
