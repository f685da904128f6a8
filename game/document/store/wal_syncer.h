#pragma once
// Makes a write-ahead-log database's commits durable off the committing thread.
//
// The document's connection commits with synchronous=NORMAL: a commit has
// written its frames to the log (the OS holds them: a crash or kill -9 of the
// application loses nothing committed) but has not waited for the disk. The
// syncer's thread then fdatasync()s the log, within a few milliseconds of each
// commit, so a power cut loses at most the commands of that moment, and the
// database stays consistent either way (SQLite's own guarantee). It also runs
// the log's checkpoints (copying the log into the database, on its own
// connection: PASSIVE, so they never block the committing thread), which SQLite
// would otherwise run inside a commit every 1000 pages.
//
// The frame thread therefore never waits for the disk; a caller that must know
// its commits are on the disk (the end of a session, `spatial-sketch edit`
// before it exits, tests) calls wait(). A sync that fails (EIO, a full disk at
// write-back) is kept as error() for the store to show and repair.
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "engine/core/result.h"

struct sqlite3;

namespace spatial::document::store {

class WalSyncer {
 public:
  // How many log pages are committed before the thread checkpoints them.
  static constexpr int kCheckpointPages = 1000;

  // Takes over `db`'s checkpoints (sqlite3_wal_hook: `db` must be in WAL mode
  // and must not change its hook or auto-checkpoint afterwards) and starts the
  // thread, with its own connection to `path` (the file `db` has open).
  static Result<std::unique_ptr<WalSyncer>> start(sqlite3* db, const std::string& path);
  // Syncs what is committed, then stops the thread (before `db` is closed).
  ~WalSyncer();
  WalSyncer(const WalSyncer&) = delete;
  WalSyncer& operator=(const WalSyncer&) = delete;

  // Blocks until every commit made so far is on the disk; the first sync error, if any.
  Status wait();
  // The first sync or checkpoint error since the last take_error() (empty: none).
  std::string take_error();

  struct Stats {
    std::uint64_t commits = 0, syncs = 0, checkpoints = 0;
    double max_lag_ms = 0.0;  // the longest a commit waited for its sync
  };
  Stats stats() const;
  void reset_max_lag();  // max_lag_ms from now on (a benchmark's runs)

 private:
  WalSyncer(sqlite3* db, sqlite3* own, std::string path);
  static int on_commit(void* self, sqlite3* db, const char* name, int pages);
  void run();

  sqlite3* db_;   // the committing connection (its thread)
  sqlite3* own_;  // the syncer's connection (its thread)
  std::string wal_path_;
  int wal_fd_ = -1;

  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::uint64_t committed_ = 0, synced_ = 0;  // commits counted, and synced
  int log_pages_ = 0;                         // the log's size at the last commit
  std::deque<std::chrono::steady_clock::time_point> commit_times_;  // of the commits not synced yet
  bool stop_ = false;
  std::string error_;
  Stats stats_;
  std::thread thread_;
};

}  // namespace spatial::document::store
