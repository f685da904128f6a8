#pragma once
// The .ssk file: the design document and its whole undo tree in an SQLite
// database (schema: docs/FILE_FORMAT.md; `sqlite3 design.ssk .schema`).
//
//   objects (id, state)          the document now: each object's current state
//   states (id, object, kind)    an object as it was at some moment ...
//   state_fields (state, field, value)  ... field by field ("samples", "curve", "colour"...)
//   vals (id, hash, data)        the fields' values (value_codec.h), each stored once:
//                                a state that changes one field shares the others
//   nodes (id, parent, command, params, ...)  the history tree
//   changes (node, seq, object, before, after)  each node's delta, as states
//   damaged (seq, json)          objects that could not be read, kept verbatim
//   meta (key, value)            format, the document's header (ids, settings), current node, other fields
//
// Durable per command: the store is the editor's observer, and every executed
// command (a new node, or a merged drag frame rewriting its own node), every
// undo / redo / checkout and every name is one SQLite transaction, committed
// to the write-ahead log before the editor returns. A kill -9 (or any crash of
// the application) loses nothing that was committed; a drag costs only its
// own node's rows. The commit does not wait for the disk: the store's syncer
// thread (wal_syncer.h) fdatasync()s the log a few milliseconds later and runs
// the checkpoints, so the frame thread never waits for the disk, and a power
// cut loses at most the commands of those milliseconds (the file stays
// consistent). wait_durable() waits for the disk where a caller must.
//
// A drag's frames (merged into one node: Editor::execute's merge key): the
// first frame is a new node, committed and synced like any command. The later
// ones are written at most once every kDragWriteIntervalS of the frames' own
// time (HistoryNode::time_s) and without waiting for the disk; a frame that
// comes sooner only marks the node as pending, and the pending frame is
// written by the next write of any kind (the next command, undo, name, sync,
// backup, the store's end) or by tick() once the interval has passed. So a
// drag costs the frame thread a write every few frames, not every frame, and
// a crash mid-drag leaves the drag at an earlier frame (at most the interval
// and the disk's own delay behind), whole, never half-written.
//
// Not thread-safe: one store, one editor, the main thread (the syncer's
// thread touches only its own connection and the log file).
#include <cstdint>
#include <deque>
#include <map>
#include <set>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <unordered_map>
#include <vector>

#include "engine/core/result.h"
#include "game/document/document.h"
#include "game/document/editor.h"
#include "game/document/history.h"
#include "game/document/store/wal_syncer.h"

struct sqlite3;
struct sqlite3_stmt;

namespace spatial::document::store {

inline constexpr int kSchemaVersion = 1;
// The longest a drag's frames go unwritten (see the top of this file): 0.2 s,
// a dozen frames of the wall's 60 Hz.
inline constexpr double kDragWriteIntervalS = 0.2;
inline constexpr std::int32_t kApplicationId = 0x53534b31;  // "SSK1"

// True when the file begins with SQLite's header (else: the JSON format of version 1, or not a document).
bool is_store_file(const std::string& path);

struct StoreLoad {
  std::vector<std::string> problems;                         // damaged parts (the rest was loaded)
  nlohmann::json unknown_fields = nlohmann::json::object();  // the file's other top-level fields
};

class DocumentStore final : public CommandObserver {
 public:
  // A new .ssk at `path` (an existing file there is refused) holding `doc`
  // and `history` as they are; the store then follows the editor that owns them.
  static Result<std::unique_ptr<DocumentStore>> create(const std::string& path, const Document& doc,
                                                       const History& history,
                                                       const nlohmann::json& unknown_fields = nlohmann::json::object());
  // Opens an .ssk and loads it into `doc` and `history` (replacing what they
  // held). Errors name the file and what is wrong (not an SQLite file, a
  // newer schema, a damaged database: then the backups that exist are named).
  static Result<std::unique_ptr<DocumentStore>> open(const std::string& path, Document& doc, History& history,
                                                     StoreLoad* load = nullptr);
  ~DocumentStore() override;
  DocumentStore(const DocumentStore&) = delete;
  DocumentStore& operator=(const DocumentStore&) = delete;

  // CommandObserver: one transaction each (see the top of this file).
  void executed(const HistoryNode& node, bool merged) override;
  void moved(NodeId current) override;
  void named(NodeId node, const std::string& name) override;

  // Writes the pending drag frame (see the top of this file), if there is one, now.
  void flush();
  // Called once a frame with the frame's time: writes the pending drag frame
  // once kDragWriteIntervalS has passed since its drag was last written (the
  // drag's last frames, when the pen has stopped), and takes up an error the
  // syncer met (error()).
  void tick(double time_s);
  // Writes the pending drag frame and waits until everything committed is on
  // the disk (the syncer's fdatasync); the store's error() if it is not.
  Status wait_durable();
  // The syncer's counts (commits, syncs, checkpoints, the longest wait for the disk).
  WalSyncer::Stats durability() const;
  void reset_durability_max_lag() {
    if (syncer_) syncer_->reset_max_lag();
  }
  // Whether a drag frame is waiting to be written.
  [[nodiscard]] bool pending() const { return pending_ != 0; }

  // The first write error since the file was last whole (the HUD shows it); the
  // document in memory is unaffected. While there is one, every command tries
  // to write the whole document again (a full disk that has room again: the
  // error clears and nothing is lost).
  const std::string& error() const { return error_; }
  const std::string& path() const { return path_; }
  // The file's other top-level fields (the designer's choices: workbench_state.h).
  Status set_unknown_fields(const nlohmann::json& fields);
  // Rewrites the whole store from `doc` and `history` in one transaction
  // (after a load that dropped damaged parts, `history --checkout`, ...).
  Status rewrite(const nlohmann::json& unknown_fields);
  // Catches up with an editor that ran without the store as its observer (a
  // script of several commands, all or nothing: `spatial-sketch edit`): the
  // nodes recorded since, the objects moved to the current node, names given;
  // one transaction. Nodes recorded before must not have changed since
  // (no merge into them), and none removed.
  Status sync();
  // A consistent copy of the database at `to` (SQLite's online backup API),
  // written to `to`.tmp, synced and renamed over `to`.
  // The pending drag frame is written first.
  Status backup(const std::string& to);

  // The largest the file may grow, in pages (SQLite's max_page_count; 0: no
  // larger than now): for tests, a full disk without filling one.
  void limit_pages_for_tests(std::int64_t pages);

  struct Stats {
    std::int64_t objects = 0, states = 0, values = 0, nodes = 0;
    std::int64_t value_bytes = 0;  // the values' data, all together
  };
  Result<Stats> stats() const;

 private:
  DocumentStore(sqlite3* db, std::string path, const Document& doc, const History& history);
  Status init_schema();
  Status write_all(const nlohmann::json& unknown_fields);
  // apply: the objects table follows the node (false: its rows only, sync()).
  Status write_node(const HistoryNode& node, bool merged, bool apply = true);
  Status write_moved(NodeId from, NodeId to);
  Result<std::int64_t> put_state(const nlohmann::json& object);
  Result<std::int64_t> put_value(const nlohmann::json& value);
  Status set_object(ObjectId id, std::int64_t state);  // state 0: erased
  Status collect(const std::vector<std::int64_t>& states);  // deletes those no longer referenced
  Status collect_values(const std::set<std::int64_t>& values);  // likewise
  Status set_meta(const std::string& key, const std::string& value);
  Status write_document_meta();
  void fail(const std::string& what, const std::string& message);
  bool heal();  // after an error: rewrites everything (true: this call is handled)
  sqlite3_stmt* statement(const char* sql);

  sqlite3* db_ = nullptr;
  std::string path_;
  const Document& doc_;
  const History& history_;
  NodeId current_ = 0;              // the node the database's objects table shows
  std::vector<NodeId> parents_;     // node id -> parent (for moves)
  std::unordered_map<std::string, sqlite3_stmt*> statements_;
  std::unordered_map<std::uint64_t, std::vector<std::int64_t>> values_by_hash_;
  std::unordered_map<std::uint64_t, std::vector<std::int64_t>> states_by_hash_;
  std::string error_;
  nlohmann::json unknown_fields_ = nlohmann::json::object();
  struct CachedField {
    nlohmann::json value;
    std::int64_t id = 0;
  };
  std::unordered_map<ObjectId, std::map<std::string, CachedField>> recent_;  // put_state's cache
  std::deque<ObjectId> recent_order_;
  void forget_value(std::int64_t value);
  void start_syncer();  // else every commit syncs itself (synchronous=FULL)
  std::unique_ptr<WalSyncer> syncer_;
  std::string written_header_;  // meta "document" as last written
  void write_executed(const HistoryNode& node, bool merged);
  NodeId pending_ = 0;          // a merged node whose latest frame is not written yet
  NodeId drag_node_ = 0;        // the node last written by executed()
  double drag_written_s_ = 0.0;  // its time then
};

}  // namespace spatial::document::store
