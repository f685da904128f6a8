#include "game/document/store/wal_syncer.h"

#include <fcntl.h>
#include <sqlite3.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

namespace spatial::document::store {

Result<std::unique_ptr<WalSyncer>> WalSyncer::start(sqlite3* db, const std::string& path) {
  sqlite3* own = nullptr;
  if (sqlite3_open_v2(path.c_str(), &own, SQLITE_OPEN_READWRITE | SQLITE_OPEN_NOMUTEX, nullptr) != SQLITE_OK) {
    const std::string m = own ? sqlite3_errmsg(own) : "out of memory";
    sqlite3_close(own);
    return make_error("'" + path + "': the log's syncer cannot open it: " + m);
  }
  sqlite3_busy_timeout(own, 0);  // a checkpoint that would wait is simply tried again later
  // Its checkpoints sync the log before copying it and the database after.
  sqlite3_exec(own, "PRAGMA synchronous=NORMAL", nullptr, nullptr, nullptr);
  std::unique_ptr<WalSyncer> s(new WalSyncer(db, own, path));
  sqlite3_wal_hook(db, &WalSyncer::on_commit, s.get());  // replaces the automatic checkpoints
  s->thread_ = std::thread([p = s.get()] { p->run(); });
  return s;
}

WalSyncer::WalSyncer(sqlite3* db, sqlite3* own, std::string path)
    : db_(db), own_(own), wal_path_(std::move(path) + "-wal") {}

WalSyncer::~WalSyncer() {
  sqlite3_wal_hook(db_, nullptr, nullptr);
  {
    std::lock_guard lock(mutex_);
    stop_ = true;  // the thread syncs what is committed first
  }
  changed_.notify_all();
  if (thread_.joinable()) thread_.join();
  if (wal_fd_ >= 0) ::close(wal_fd_);
  sqlite3_close(own_);
}

int WalSyncer::on_commit(void* self, sqlite3*, const char*, int pages) {
  auto* s = static_cast<WalSyncer*>(self);
  {
    std::lock_guard lock(s->mutex_);
    s->commit_times_.push_back(std::chrono::steady_clock::now());
    ++s->committed_;
    ++s->stats_.commits;
    s->log_pages_ = pages;
  }
  s->changed_.notify_all();
  return SQLITE_OK;
}

void WalSyncer::run() {
  std::unique_lock lock(mutex_);
  for (;;) {
    changed_.wait(lock, [&] { return stop_ || committed_ > synced_; });
    if (committed_ == synced_) return;  // stopping, and nothing left to sync
    const std::uint64_t target = committed_;
    const int pages = log_pages_;
    lock.unlock();

    std::string error;
    if (wal_fd_ < 0) wal_fd_ = ::open(wal_path_.c_str(), O_RDONLY | O_CLOEXEC);
    if (wal_fd_ < 0) {
      error = "opening the log '" + wal_path_ + "' to sync it failed: " + std::strerror(errno);
    } else if (::fdatasync(wal_fd_) != 0) {
      error = "syncing the log '" + wal_path_ + "' failed: " + std::strerror(errno);
    }
    bool checkpointed = false;
    if (error.empty() && pages >= kCheckpointPages) {
      const int rc = sqlite3_wal_checkpoint_v2(own_, nullptr, SQLITE_CHECKPOINT_PASSIVE, nullptr, nullptr);
      checkpointed = rc == SQLITE_OK;
      if (rc != SQLITE_OK && rc != SQLITE_BUSY && rc != SQLITE_LOCKED)
        error = std::string("a checkpoint of the log failed: ") + sqlite3_errmsg(own_);
    }

    lock.lock();
    const auto now = std::chrono::steady_clock::now();
    if (!commit_times_.empty()) {  // the oldest of the commits just synced waited longest
      const double lag_ms = std::chrono::duration<double, std::milli>(now - commit_times_.front()).count();
      if (lag_ms > stats_.max_lag_ms) stats_.max_lag_ms = lag_ms;
    }
    for (std::uint64_t k = synced_; k < target && !commit_times_.empty(); ++k) commit_times_.pop_front();
    ++stats_.syncs;
    if (checkpointed) ++stats_.checkpoints, log_pages_ = 0;
    if (!error.empty() && error_.empty()) error_ = error;
    synced_ = target;
    changed_.notify_all();
  }
}

Status WalSyncer::wait() {
  std::unique_lock lock(mutex_);
  const std::uint64_t target = committed_;
  changed_.wait(lock, [&] { return synced_ >= target; });
  if (!error_.empty()) return make_error(error_);
  return {};
}

std::string WalSyncer::take_error() {
  std::lock_guard lock(mutex_);
  return std::exchange(error_, std::string());
}

void WalSyncer::reset_max_lag() {
  std::lock_guard lock(mutex_);
  stats_.max_lag_ms = 0.0;
}

WalSyncer::Stats WalSyncer::stats() const {
  std::lock_guard lock(mutex_);
  return stats_;
}

}  // namespace spatial::document::store
