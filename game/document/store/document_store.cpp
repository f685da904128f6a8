#include "game/document/store/document_store.h"

#include <fcntl.h>
#include <sqlite3.h>
#include <unistd.h>

#include <cstdio>
#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <utility>

#include "game/document/store/value_codec.h"

namespace spatial::document::store {

using nlohmann::json;

namespace {

// The schema, version 1 (docs/FILE_FORMAT.md explains every table and column).
constexpr const char* kSchema = R"sql(
CREATE TABLE meta(
  key TEXT PRIMARY KEY,        -- format, document (JSON: next_id, site, id_blocks, settings), current_node, unknown_fields
  value TEXT NOT NULL
) WITHOUT ROWID;
CREATE TABLE vals(
  id INTEGER PRIMARY KEY,
  hash INTEGER NOT NULL,       -- FNV-1a 64 of data (as a signed integer)
  data BLOB NOT NULL           -- a value: CBOR with packed float64 arrays (value_codec.h)
);
CREATE INDEX vals_by_hash ON vals(hash);
CREATE TABLE states(
  id INTEGER PRIMARY KEY,
  object INTEGER NOT NULL,     -- the object's id
  kind TEXT NOT NULL,          -- layer, stroke, ribbon, curve, surface, guide, or a newer kind
  hash INTEGER NOT NULL        -- of (object, kind, fields): finds an equal state
);
CREATE INDEX states_by_hash ON states(hash);
CREATE TABLE state_fields(
  state INTEGER NOT NULL REFERENCES states(id),
  field TEXT NOT NULL,         -- a top-level field of the object: samples, curve, colour, layer, ...
  value INTEGER NOT NULL REFERENCES vals(id),
  PRIMARY KEY(state, field)
) WITHOUT ROWID;
CREATE INDEX state_fields_by_value ON state_fields(value);
CREATE TABLE objects(
  id INTEGER PRIMARY KEY,      -- the object's id
  state INTEGER NOT NULL REFERENCES states(id)
);
CREATE INDEX objects_by_state ON objects(state);
CREATE TABLE damaged(
  seq INTEGER PRIMARY KEY,
  json TEXT NOT NULL           -- an object that could not be read, written back as it came
);
CREATE TABLE nodes(
  id INTEGER PRIMARY KEY,      -- 1, 2, ... in the order they were recorded; 0 is the empty document
  parent INTEGER NOT NULL,
  command TEXT NOT NULL,       -- stroke.draw, curve.move_point, ...
  name TEXT,                   -- a design alternative's name
  merge_key TEXT,
  time_s REAL NOT NULL,
  settings_before TEXT,        -- JSON, NULL when the command left the settings alone
  settings_after TEXT
);
CREATE TABLE node_params(
  node INTEGER NOT NULL REFERENCES nodes(id),
  field TEXT NOT NULL,         -- a top-level parameter ('' holds parameters that are not an object)
  value INTEGER NOT NULL REFERENCES vals(id),
  PRIMARY KEY(node, field)
) WITHOUT ROWID;
CREATE INDEX node_params_by_value ON node_params(value);
CREATE TABLE changes(
  node INTEGER NOT NULL REFERENCES nodes(id),
  seq INTEGER NOT NULL,        -- the order the command touched its objects in
  object INTEGER NOT NULL,
  before INTEGER REFERENCES states(id),  -- NULL: the object did not exist
  after INTEGER REFERENCES states(id),   -- NULL: the command erased it
  PRIMARY KEY(node, seq)
) WITHOUT ROWID;
CREATE INDEX changes_by_before ON changes(before);
CREATE INDEX changes_by_after ON changes(after);
)sql";

std::string sqlite_message(sqlite3* db) { return db ? sqlite3_errmsg(db) : "out of memory"; }

// A prepared statement, reset on scope exit.
struct Bound {
  sqlite3_stmt* s;
  ~Bound() {
    sqlite3_reset(s);
    sqlite3_clear_bindings(s);
  }
  Bound& i64(int k, std::int64_t v) {
    sqlite3_bind_int64(s, k, v);
    return *this;
  }
  Bound& real(int k, double v) {
    sqlite3_bind_double(s, k, v);
    return *this;
  }
  Bound& text(int k, const std::string& v) {
    sqlite3_bind_text(s, k, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT);
    return *this;
  }
  Bound& null(int k) {
    sqlite3_bind_null(s, k);
    return *this;
  }
  Bound& blob(int k, const std::vector<std::uint8_t>& v) {
    sqlite3_bind_blob(s, k, v.data(), static_cast<int>(v.size()), SQLITE_STATIC);
    return *this;
  }
  Bound& opt_state(int k, std::int64_t v) { return v == 0 ? null(k) : i64(k, v); }
  int step() { return sqlite3_step(s); }
};

std::int64_t as_signed(std::uint64_t h) {
  std::int64_t v;
  std::memcpy(&v, &h, 8);
  return v;
}

std::uint64_t as_unsigned(std::int64_t v) {
  std::uint64_t h;
  std::memcpy(&h, &v, 8);
  return h;
}

std::uint64_t mix(std::uint64_t h, std::uint64_t v) {
  for (int k = 0; k < 8; ++k) h = (h ^ ((v >> (8 * k)) & 0xff)) * 1099511628211ull;
  return h;
}
std::uint64_t mix(std::uint64_t h, std::string_view s) {
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return (h ^ 0xff) * 1099511628211ull;  // a separator: "ab"+"c" differs from "a"+"bc"
}

// The backups that exist beside `path` (FILE.bak1, .bak2, .bak3), for a message.
std::string backups_beside(const std::string& path) {
  std::string out;
  for (int k = 1; k <= 9; ++k) {
    const std::string b = path + ".bak" + std::to_string(k);
    if (std::filesystem::exists(b)) out += (out.empty() ? "" : ", ") + b;
  }
  return out.empty() ? "no backup of it exists" : "the backups are " + out + " (open one, or copy it over the file)";
}

// A transaction that rolls back unless committed.
class Tx {
 public:
  explicit Tx(sqlite3* db) : db_(db) { ok_ = sqlite3_exec(db_, "BEGIN IMMEDIATE", nullptr, nullptr, nullptr) == SQLITE_OK; }
  ~Tx() {
    if (ok_ && !done_) sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
  }
  bool began() const { return ok_; }
  Status commit() {
    if (sqlite3_exec(db_, "COMMIT", nullptr, nullptr, nullptr) != SQLITE_OK) return make_error(sqlite_message(db_));
    done_ = true;
    return {};
  }

 private:
  sqlite3* db_;
  bool ok_ = false, done_ = false;
};

}  // namespace

bool is_store_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char head[16] = {};
  in.read(head, 16);
  return in.gcount() == 16 && std::memcmp(head, "SQLite format 3\0", 16) == 0;
}

DocumentStore::DocumentStore(sqlite3* db, std::string path, const Document& doc, const History& history)
    : db_(db), path_(std::move(path)), doc_(doc), history_(history) {}

DocumentStore::~DocumentStore() {
  flush();
  syncer_.reset();  // what is committed is on the disk
  for (auto& [sql, s] : statements_) sqlite3_finalize(s);
  if (db_) sqlite3_close(db_);
}

sqlite3_stmt* DocumentStore::statement(const char* sql) {
  auto it = statements_.find(sql);
  if (it != statements_.end()) return it->second;
  sqlite3_stmt* s = nullptr;
  if (sqlite3_prepare_v3(db_, sql, -1, SQLITE_PREPARE_PERSISTENT, &s, nullptr) != SQLITE_OK) {
    // A damaged schema: the caller's step on a null statement fails with SQLITE_MISUSE.
    fail("preparing a statement", sqlite_message(db_));
    return nullptr;
  }
  statements_.emplace(sql, s);
  return s;
}

void DocumentStore::fail(const std::string& what, const std::string& message) {
  recent_.clear();  // ids of rows the failed transaction rolled back
  recent_order_.clear();
  if (error_.empty()) error_ = "'" + path_ + "': " + what + " failed: " + message;
}

namespace {

Result<sqlite3*> open_db(const std::string& path, bool create) {
  sqlite3* db = nullptr;
  const int flags = SQLITE_OPEN_READWRITE | (create ? SQLITE_OPEN_CREATE : 0) | SQLITE_OPEN_NOMUTEX;
  if (sqlite3_open_v2(path.c_str(), &db, flags, nullptr) != SQLITE_OK) {
    const std::string m = sqlite_message(db);
    sqlite3_close(db);
    return make_error("'" + path + "' cannot be opened: " + m);
  }
  sqlite3_extended_result_codes(db, 1);
  sqlite3_busy_timeout(db, 2000);
  // The write-ahead log; a commit waits for the disk only where no syncer
  // thread does it (start_syncer, wal_syncer.h).
  const char* pragmas = "PRAGMA journal_mode=WAL; PRAGMA synchronous=NORMAL; PRAGMA foreign_keys=OFF;";
  char* err = nullptr;
  if (sqlite3_exec(db, pragmas, nullptr, nullptr, &err) != SQLITE_OK) {
    const std::string m = err ? err : sqlite_message(db);
    sqlite3_free(err);
    sqlite3_close(db);
    return make_error(m);
  }
  return db;
}

}  // namespace

Result<std::unique_ptr<DocumentStore>> DocumentStore::create(const std::string& path, const Document& doc,
                                                             const History& history, const json& unknown_fields) {
  if (std::filesystem::exists(path)) return make_error("'" + path + "' exists already; a new document is not written over it");
  auto db = open_db(path, true);
  if (!db) return make_error("'" + path + "' cannot be written as a document database: " + db.error().message);
  std::unique_ptr<DocumentStore> store(new DocumentStore(*db, path, doc, history));
  if (Status s = store->init_schema(); !s) return s.error();
  store->start_syncer();
  if (Status s = store->write_all(unknown_fields); !s) return s.error();
  return store;
}

Status DocumentStore::init_schema() {
  char* err = nullptr;
  std::string sql = std::string("BEGIN;") + kSchema + "PRAGMA user_version=" + std::to_string(kSchemaVersion) +
                    "; PRAGMA application_id=" + std::to_string(kApplicationId) + "; COMMIT;";
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
    const std::string m = err ? err : sqlite_message(db_);
    sqlite3_free(err);
    return make_error("'" + path_ + "': the schema could not be written: " + m);
  }
  return {};
}

Status DocumentStore::set_meta(const std::string& key, const std::string& value) {
  Bound b{statement("INSERT OR REPLACE INTO meta(key, value) VALUES(?, ?)")};
  if (b.text(1, key).text(2, value).step() != SQLITE_DONE) return make_error(sqlite_message(db_));
  return {};
}

Status DocumentStore::write_document_meta() {
  if (Status s = set_meta("current_node", std::to_string(history_.current())); !s) return s;
  // next_id, site, id_blocks, settings (Document::header_json), only when they changed.
  std::string header = doc_.header_json().dump();
  if (header == written_header_) return {};
  if (Status s = set_meta("document", header); !s) return s;
  written_header_ = std::move(header);
  return {};
}

Result<std::int64_t> DocumentStore::put_value(const json& value) {
  const std::vector<std::uint8_t> bytes = encode_value(value);
  const std::uint64_t h = value_hash(bytes);
  for (std::int64_t id : values_by_hash_[h]) {  // equal hashes: compare the bytes
    Bound b{statement("SELECT data FROM vals WHERE id = ?")};
    if (b.i64(1, id).step() != SQLITE_ROW) continue;
    const auto n = static_cast<std::size_t>(sqlite3_column_bytes(b.s, 0));
    if (n == bytes.size() && std::memcmp(sqlite3_column_blob(b.s, 0), bytes.data(), n) == 0) return id;
  }
  Bound b{statement("INSERT INTO vals(hash, data) VALUES(?, ?)")};
  if (b.i64(1, as_signed(h)).blob(2, bytes).step() != SQLITE_DONE) return make_error(sqlite_message(db_));
  const std::int64_t id = sqlite3_last_insert_rowid(db_);
  values_by_hash_[h].push_back(id);
  return id;
}

Result<std::int64_t> DocumentStore::put_state(const json& object) {
  if (!object.is_object() || !object.contains("id") || !object["id"].is_number_unsigned() || !object.contains("kind") ||
      !object["kind"].is_string())
    return make_error("an object without an id and a kind: " + object.dump().substr(0, 80));
  const auto id = object["id"].get<ObjectId>();
  const std::string kind = object["kind"].get<std::string>();
  std::vector<std::pair<std::string, std::int64_t>> fields;  // sorted by name (json objects are)
  // The fields of an object edited a moment ago (a drag frame) are mostly the same
  // values as last time: found by comparing them, not by encoding them again.
  auto& cached = recent_[id];
  recent_order_.push_back(id);
  for (auto it = object.begin(); it != object.end(); ++it) {
    if (it.key() == "id" || it.key() == "kind") continue;
    if (const auto c = cached.find(it.key()); c != cached.end() && c->second.value == it.value()) {
      fields.emplace_back(it.key(), c->second.id);
      continue;
    }
    auto v = put_value(it.value());
    if (!v) return v.error();
    fields.emplace_back(it.key(), *v);
    cached[it.key()] = {it.value(), *v};
  }
  while (recent_order_.size() > 64) {  // a few objects' worth: the ones being edited now
    const ObjectId old = recent_order_.front();
    recent_order_.pop_front();
    if (std::find(recent_order_.begin(), recent_order_.end(), old) == recent_order_.end()) recent_.erase(old);
  }
  std::uint64_t h = mix(mix(1469598103934665603ull, id), kind);
  for (const auto& [name, v] : fields) h = mix(mix(h, name), static_cast<std::uint64_t>(v));
  for (std::int64_t sid : states_by_hash_[h]) {  // an equal state: the same object, kind and fields
    Bound s{statement("SELECT object, kind FROM states WHERE id = ?")};
    if (s.i64(1, sid).step() != SQLITE_ROW || static_cast<ObjectId>(sqlite3_column_int64(s.s, 0)) != id ||
        kind != reinterpret_cast<const char*>(sqlite3_column_text(s.s, 1)))
      continue;
    std::vector<std::pair<std::string, std::int64_t>> stored;
    Bound f{statement("SELECT field, value FROM state_fields WHERE state = ? ORDER BY field")};
    f.i64(1, sid);
    while (f.step() == SQLITE_ROW)
      stored.emplace_back(reinterpret_cast<const char*>(sqlite3_column_text(f.s, 0)), sqlite3_column_int64(f.s, 1));
    if (stored == fields) return sid;
  }
  {
    Bound s{statement("INSERT INTO states(object, kind, hash) VALUES(?, ?, ?)")};
    if (s.i64(1, static_cast<std::int64_t>(id)).text(2, kind).i64(3, as_signed(h)).step() != SQLITE_DONE)
      return make_error(sqlite_message(db_));
  }
  const std::int64_t sid = sqlite3_last_insert_rowid(db_);
  for (const auto& [name, v] : fields) {
    Bound f{statement("INSERT INTO state_fields(state, field, value) VALUES(?, ?, ?)")};
    if (f.i64(1, sid).text(2, name).i64(3, v).step() != SQLITE_DONE) return make_error(sqlite_message(db_));
  }
  states_by_hash_[h].push_back(sid);
  return sid;
}

Status DocumentStore::set_object(ObjectId id, std::int64_t state) {
  if (state == 0) {
    Bound b{statement("DELETE FROM objects WHERE id = ?")};
    if (b.i64(1, static_cast<std::int64_t>(id)).step() != SQLITE_DONE) return make_error(sqlite_message(db_));
    return {};
  }
  Bound b{statement("INSERT OR REPLACE INTO objects(id, state) VALUES(?, ?)")};
  if (b.i64(1, static_cast<std::int64_t>(id)).i64(2, state).step() != SQLITE_DONE)
    return make_error(sqlite_message(db_));
  return {};
}

Status DocumentStore::collect(const std::vector<std::int64_t>& candidates) {
  std::set<std::int64_t> states(candidates.begin(), candidates.end());
  states.erase(0);
  std::set<std::int64_t> values;
  for (std::int64_t s : states) {
    Bound used{statement(
        "SELECT EXISTS(SELECT 1 FROM objects WHERE state = ?1) OR EXISTS(SELECT 1 FROM changes WHERE before = ?1) OR "
        "EXISTS(SELECT 1 FROM changes WHERE after = ?1)")};
    if (used.i64(1, s).step() != SQLITE_ROW) return make_error(sqlite_message(db_));
    if (sqlite3_column_int(used.s, 0) != 0) continue;
    {
      Bound f{statement("SELECT value FROM state_fields WHERE state = ?")};
      f.i64(1, s);
      while (f.step() == SQLITE_ROW) values.insert(sqlite3_column_int64(f.s, 0));
    }
    {
      Bound q{statement("SELECT hash FROM states WHERE id = ?")};
      if (q.i64(1, s).step() == SQLITE_ROW) std::erase(states_by_hash_[as_unsigned(sqlite3_column_int64(q.s, 0))], s);
    }
    Bound d1{statement("DELETE FROM state_fields WHERE state = ?")};
    Bound d2{statement("DELETE FROM states WHERE id = ?")};
    if (d1.i64(1, s).step() != SQLITE_DONE || d2.i64(1, s).step() != SQLITE_DONE)
      return make_error(sqlite_message(db_));
  }
  return collect_values(values);
}

Status DocumentStore::collect_values(const std::set<std::int64_t>& values) {
  for (std::int64_t v : values) {
    Bound used{statement(
        "SELECT EXISTS(SELECT 1 FROM state_fields WHERE value = ?1) OR EXISTS(SELECT 1 FROM node_params WHERE value = "
        "?1)")};
    if (used.i64(1, v).step() != SQLITE_ROW) return make_error(sqlite_message(db_));
    if (sqlite3_column_int(used.s, 0) != 0) continue;
    {
      Bound q{statement("SELECT hash FROM vals WHERE id = ?")};
      if (q.i64(1, v).step() == SQLITE_ROW) std::erase(values_by_hash_[as_unsigned(sqlite3_column_int64(q.s, 0))], v);
    }
    forget_value(v);
    Bound d{statement("DELETE FROM vals WHERE id = ?")};
    if (d.i64(1, v).step() != SQLITE_DONE) return make_error(sqlite_message(db_));
  }
  return {};
}

void DocumentStore::forget_value(std::int64_t v) {
  for (auto& [object, fields] : recent_) std::erase_if(fields, [v](const auto& f) { return f.second.id == v; });
}

Status DocumentStore::write_node(const HistoryNode& node, bool merged, bool apply) {
  std::vector<std::int64_t> garbage;
  std::vector<std::int64_t> old_values;
  const auto nid = static_cast<std::int64_t>(node.id);
  std::unordered_map<ObjectId, std::int64_t> prior_before;  // a merged node keeps its first frame's befores
  if (merged) {  // a drag frame: the node's own rows are rewritten, nothing else
    {
      Bound q{statement("SELECT object, before, after FROM changes WHERE node = ?")};
      q.i64(1, nid);
      while (q.step() == SQLITE_ROW) {
        prior_before[static_cast<ObjectId>(sqlite3_column_int64(q.s, 0))] = sqlite3_column_int64(q.s, 1);
        garbage.push_back(sqlite3_column_int64(q.s, 1));
        garbage.push_back(sqlite3_column_int64(q.s, 2));
      }
    }
    {
      Bound q{statement("SELECT value FROM node_params WHERE node = ?")};
      q.i64(1, nid);
      while (q.step() == SQLITE_ROW) old_values.push_back(sqlite3_column_int64(q.s, 0));
    }
    Bound d1{statement("DELETE FROM changes WHERE node = ?")};
    Bound d2{statement("DELETE FROM node_params WHERE node = ?")};
    Bound d3{statement("DELETE FROM nodes WHERE id = ?")};
    if (d1.i64(1, nid).step() != SQLITE_DONE || d2.i64(1, nid).step() != SQLITE_DONE ||
        d3.i64(1, nid).step() != SQLITE_DONE)
      return make_error(sqlite_message(db_));
  }
  {
    Bound b{statement(
        "INSERT INTO nodes(id, parent, command, name, merge_key, time_s, settings_before, settings_after) "
        "VALUES(?, ?, ?, ?, ?, ?, ?, ?)")};
    b.i64(1, nid).i64(2, static_cast<std::int64_t>(node.parent)).text(3, node.command).real(6, node.time_s);
    if (!node.name.empty()) b.text(4, node.name);
    if (!node.merge_key.empty()) b.text(5, node.merge_key);
    if (!node.delta.settings_before.is_null())
      b.text(7, node.delta.settings_before.dump()).text(8, node.delta.settings_after.dump());
    if (b.step() != SQLITE_DONE) return make_error(sqlite_message(db_));
  }
  auto put_param = [&](const std::string& field, const json& v) -> Status {
    auto id = put_value(v);
    if (!id) return id.error();
    Bound b{statement("INSERT INTO node_params(node, field, value) VALUES(?, ?, ?)")};
    if (b.i64(1, nid).text(2, field).i64(3, *id).step() != SQLITE_DONE) return make_error(sqlite_message(db_));
    return {};
  };
  if (const json& params = node.params.json(); params.is_object()) {
    for (auto it = params.begin(); it != params.end(); ++it)
      if (Status s = put_param(it.key(), it.value()); !s) return s;
  } else if (Status s = put_param("", params); !s) {
    return s;
  }
  std::int64_t seq = 0;
  for (const ObjectChange& c : node.delta.objects) {
    std::int64_t before = 0, after = 0;
    if (const auto prior = prior_before.find(c.id); prior != prior_before.end() && prior->second != 0 &&
                                                     !c.before.is_null()) {
      before = prior->second;  // History keeps a merged node's first before: the same state
    } else if (!c.before.is_null()) {
      auto s = put_state(c.before.json());
      if (!s) return s.error();
      before = *s;
    }
    if (!c.after.is_null()) {
      auto s = put_state(c.after.json());
      if (!s) return s.error();
      after = *s;
    }
    {
      Bound b{statement("INSERT INTO changes(node, seq, object, before, after) VALUES(?, ?, ?, ?, ?)")};
      b.i64(1, nid).i64(2, seq++).i64(3, static_cast<std::int64_t>(c.id)).opt_state(4, before).opt_state(5, after);
      if (b.step() != SQLITE_DONE) return make_error(sqlite_message(db_));
    }
    if (!apply) continue;
    {
      Bound q{statement("SELECT state FROM objects WHERE id = ?")};
      if (q.i64(1, static_cast<std::int64_t>(c.id)).step() == SQLITE_ROW) garbage.push_back(sqlite3_column_int64(q.s, 0));
    }
    if (Status s = set_object(c.id, after); !s) return s;
  }
  if (node.id >= parents_.size()) parents_.resize(node.id + 1, 0);
  parents_[node.id] = node.parent;
  if (!apply) return {};
  current_ = node.id;
  if (Status s = write_document_meta(); !s) return s;
  if (Status s = collect(garbage); !s) return s;
  // A merged node's old parameters: the values nothing else uses any more.
  return collect_values(std::set<std::int64_t>(old_values.begin(), old_values.end()));
}

bool DocumentStore::heal() {
  if (error_.empty()) return false;
  // After a failed write (a full disk) the file is as it was at its last commit, and
  // the commands since are only in memory: each new one tries to write everything.
  if (write_all(unknown_fields_)) error_.clear();
  return true;
}

void DocumentStore::executed(const HistoryNode& node, bool merged) {
  // A drag's later frame soon after its last write waits (the top of document_store.h).
  if (merged && node.id == drag_node_ && error_.empty() && node.time_s >= drag_written_s_ &&
      node.time_s - drag_written_s_ < kDragWriteIntervalS) {
    pending_ = node.id;
    return;
  }
  if (pending_ != 0 && pending_ != node.id) flush();
  pending_ = 0;
  write_executed(node, merged);
}

void DocumentStore::flush() {
  if (pending_ == 0) return;
  const NodeId n = std::exchange(pending_, 0);
  if (n <= history_.size()) write_executed(history_.node(n), /*merged=*/true);
}

void DocumentStore::tick(double time_s) {
  if (pending_ != 0 && (time_s - drag_written_s_ >= kDragWriteIntervalS || time_s < drag_written_s_)) flush();
  if (syncer_)
    if (const std::string e = syncer_->take_error(); !e.empty()) fail("writing to the disk", e);
}

void DocumentStore::start_syncer() {
  auto s = WalSyncer::start(db_, path_);
  if (s) {
    syncer_ = std::move(*s);
    return;
  }
  // No second connection: every commit waits for the disk itself.
  sqlite3_exec(db_, "PRAGMA synchronous=FULL", nullptr, nullptr, nullptr);
}

Status DocumentStore::wait_durable() {
  flush();
  if (syncer_)
    if (Status s = syncer_->wait(); !s) {
      fail("writing to the disk", s.error().message);
      (void)syncer_->take_error();
      return make_error(error_);
    }
  if (!error_.empty()) return make_error(error_);
  return {};
}

WalSyncer::Stats DocumentStore::durability() const { return syncer_ ? syncer_->stats() : WalSyncer::Stats{}; }

void DocumentStore::write_executed(const HistoryNode& node, bool merged) {
  drag_node_ = node.id;
  drag_written_s_ = node.time_s;
  if (heal()) return;
  Tx tx(db_);
  if (!tx.began()) return fail("saving '" + node.command + "'", sqlite_message(db_));
  if (Status s = write_node(node, merged); !s) return fail("saving '" + node.command + "'", s.error().message);
  if (Status s = tx.commit(); !s) return fail("saving '" + node.command + "'", s.error().message);
}

Status DocumentStore::write_moved(NodeId from, NodeId to) {
  // Undo from `from` up to the common ancestor, then redo down to `to`: the
  // objects table takes each change's before (undo) or after (redo) state.
  auto depth = [&](NodeId n) {
    int d = 0;
    while (n != 0 && n < parents_.size()) n = parents_[n], ++d;
    return d;
  };
  std::vector<NodeId> up, down;
  NodeId a = from, b = to;
  int da = depth(a), db = depth(b);
  while (da > db) up.push_back(a), a = parents_[a], --da;
  while (db > da) down.push_back(b), b = parents_[b], --db;
  while (a != b) {
    up.push_back(a), a = parents_[a];
    down.push_back(b), b = parents_[b];
  }
  std::vector<std::int64_t> garbage;
  auto apply = [&](NodeId n, bool forward) -> Status {
    std::vector<std::pair<ObjectId, std::int64_t>> rows;
    {
      Bound q{statement(forward ? "SELECT object, after FROM changes WHERE node = ? ORDER BY seq"
                                : "SELECT object, before FROM changes WHERE node = ? ORDER BY seq DESC")};
      q.i64(1, static_cast<std::int64_t>(n));
      while (q.step() == SQLITE_ROW)
        rows.emplace_back(static_cast<ObjectId>(sqlite3_column_int64(q.s, 0)), sqlite3_column_int64(q.s, 1));
    }
    for (const auto& [object, state] : rows) {
      {
        Bound q{statement("SELECT state FROM objects WHERE id = ?")};
        if (q.i64(1, static_cast<std::int64_t>(object)).step() == SQLITE_ROW)
          garbage.push_back(sqlite3_column_int64(q.s, 0));
      }
      if (Status s = set_object(object, state); !s) return s;
    }
    return {};
  };
  for (NodeId n : up)
    if (Status s = apply(n, false); !s) return s;
  for (auto it = down.rbegin(); it != down.rend(); ++it)
    if (Status s = apply(*it, true); !s) return s;
  current_ = to;
  if (Status s = write_document_meta(); !s) return s;
  return collect(garbage);  // states written at creation that no change explains
}

void DocumentStore::moved(NodeId current) {
  flush();
  drag_node_ = 0;
  if (heal()) return;
  Tx tx(db_);
  if (!tx.began()) return fail("saving an undo or redo", sqlite_message(db_));
  if (Status s = write_moved(current_, current); !s) return fail("saving an undo or redo", s.error().message);
  if (Status s = tx.commit(); !s) return fail("saving an undo or redo", s.error().message);
}

void DocumentStore::named(NodeId node, const std::string& name) {
  flush();
  if (heal()) return;
  Bound b{statement("UPDATE nodes SET name = ? WHERE id = ?")};
  if (name.empty()) {
    b.null(1);
  } else {
    b.text(1, name);
  }
  if (b.i64(2, static_cast<std::int64_t>(node)).step() != SQLITE_DONE)
    fail("saving the name '" + name + "'", sqlite_message(db_));
}

Status DocumentStore::set_unknown_fields(const json& fields) {
  flush();
  unknown_fields_ = fields.is_object() ? fields : json::object();
  if (Status s = set_meta("unknown_fields", (fields.is_object() ? fields : json::object()).dump()); !s)
    return make_error("'" + path_ + "': " + s.error().message);
  return {};
}

Status DocumentStore::write_all(const json& unknown_fields) {
  pending_ = 0;  // everything is written, the pending frame too
  drag_node_ = 0;
  // What is still only in a file (states and parameters read when first used) is read
  // first: the rows are about to be written anew, under new ids.
  try {
    for (NodeId n = 1; n <= history_.size(); ++n) {
      const HistoryNode& node = history_.node(n);
      (void)node.params.json();
      for (const ObjectChange& c : node.delta.objects) (void)c.before.json(), (void)c.after.json();
    }
  } catch (const UnreadableState& e) {
    return make_error("'" + path_ + "': the history cannot be written: " + e.what());
  }
  Tx tx(db_);
  if (!tx.began()) return make_error("'" + path_ + "': " + sqlite_message(db_));
  const char* clear =
      "DELETE FROM objects; DELETE FROM changes; DELETE FROM node_params; DELETE FROM nodes; DELETE FROM "
      "state_fields; DELETE FROM states; DELETE FROM vals; DELETE FROM damaged; DELETE FROM meta;";
  if (sqlite3_exec(db_, clear, nullptr, nullptr, nullptr) != SQLITE_OK)
    return make_error("'" + path_ + "': " + sqlite_message(db_));
  values_by_hash_.clear();
  states_by_hash_.clear();
  written_header_.clear();
  recent_.clear();
  recent_order_.clear();
  parents_.assign(history_.size() + 1, 0);
  auto failed = [&](const Status& s) { return make_error("'" + path_ + "': " + s.error().message); };
  if (Status s = set_meta("format", "spatial-sketch-document"); !s) return failed(s);
  if (Status s = set_unknown_fields(json(unknown_fields)); !s) return s;
  // The history first (each node's states), then the document's objects (mostly the same states).
  for (NodeId n = 1; n <= history_.size(); ++n)
    if (Status s = write_node(history_.node(n), false); !s) return failed(s);
  // Writing the nodes left the objects table at the last node recorded, not at the
  // current one: it is the document's objects, as they are.
  if (sqlite3_exec(db_, "DELETE FROM objects", nullptr, nullptr, nullptr) != SQLITE_OK)
    return make_error("'" + path_ + "': " + sqlite_message(db_));
  const json objects = doc_.to_json()["objects"];
  std::int64_t seq = 0;
  for (const json& o : objects) {
    const bool readable = o.is_object() && o.contains("id") && o["id"].is_number_unsigned() &&
                          doc_.contains(o["id"].get<ObjectId>()) && o.contains("kind") && o["kind"].is_string();
    if (!readable) {
      Bound b{statement("INSERT INTO damaged(seq, json) VALUES(?, ?)")};
      if (b.i64(1, seq++).text(2, o.dump()).step() != SQLITE_DONE) return make_error(sqlite_message(db_));
      continue;
    }
    auto state = put_state(o);
    if (!state) return failed(state.error());
    if (Status s = set_object(o["id"].get<ObjectId>(), *state); !s) return failed(s);
  }
  current_ = history_.current();
  if (Status s = write_document_meta(); !s) return failed(s);
  return tx.commit();
}

Status DocumentStore::rewrite(const json& unknown_fields) { return write_all(unknown_fields); }

Status DocumentStore::sync() {
  flush();
  if (!error_.empty()) {
    if (Status s = write_all(unknown_fields_); !s) return s;
    error_.clear();
    return {};
  }
  Tx tx(db_);
  if (!tx.began()) return make_error("'" + path_ + "': " + sqlite_message(db_));
  auto failed = [&](const Status& s) { return make_error("'" + path_ + "': " + s.error().message); };
  // The nodes recorded since the file last followed the editor, then the objects
  // moved from the node the file shows to the current one, along the tree.
  const NodeId written = parents_.empty() ? 0 : parents_.size() - 1;
  for (NodeId n = written + 1; n <= history_.size(); ++n)
    if (Status s = write_node(history_.node(n), false, /*apply=*/false); !s) return failed(s);
  if (Status s = write_moved(current_, history_.current()); !s) return failed(s);
  for (NodeId n = 1; n <= history_.size(); ++n)  // names given meanwhile
    if (n > written || !history_.node(n).name.empty()) {
      Bound b{statement("UPDATE nodes SET name = ? WHERE id = ?")};
      if (history_.node(n).name.empty()) {
        b.null(1);
      } else {
        b.text(1, history_.node(n).name);
      }
      if (b.i64(2, static_cast<std::int64_t>(n)).step() != SQLITE_DONE) return make_error(sqlite_message(db_));
    }
  return tx.commit();
}

void DocumentStore::limit_pages_for_tests(std::int64_t pages) {
  std::string sql = "PRAGMA max_page_count = " + std::to_string(pages);
  if (pages == 0) {
    sqlite3_stmt* s = nullptr;
    if (sqlite3_prepare_v2(db_, "PRAGMA page_count", -1, &s, nullptr) == SQLITE_OK && sqlite3_step(s) == SQLITE_ROW)
      sql = "PRAGMA max_page_count = " + std::to_string(sqlite3_column_int64(s, 0));
    sqlite3_finalize(s);
  }
  sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, nullptr);
}

Result<DocumentStore::Stats> DocumentStore::stats() const {
  Stats st;
  auto count = [&](const char* sql) -> std::int64_t {
    sqlite3_stmt* s = nullptr;
    std::int64_t n = -1;
    if (sqlite3_prepare_v2(db_, sql, -1, &s, nullptr) == SQLITE_OK && sqlite3_step(s) == SQLITE_ROW)
      n = sqlite3_column_int64(s, 0);
    sqlite3_finalize(s);
    return n;
  };
  st.objects = count("SELECT count(*) FROM objects");
  st.states = count("SELECT count(*) FROM states");
  st.values = count("SELECT count(*) FROM vals");
  st.nodes = count("SELECT count(*) FROM nodes");
  st.value_bytes = count("SELECT coalesce(sum(length(data)), 0) FROM vals");
  if (st.objects < 0 || st.states < 0 || st.values < 0 || st.nodes < 0) return make_error(sqlite_message(db_));
  return st;
}

Status DocumentStore::backup(const std::string& to) {
  flush();
  const std::string tmp = to + ".tmp";
  std::filesystem::remove(tmp);
  sqlite3* dest = nullptr;
  if (sqlite3_open_v2(tmp.c_str(), &dest, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr) != SQLITE_OK) {
    const std::string m = sqlite_message(dest);
    sqlite3_close(dest);
    return make_error("backup '" + to + "': " + m);
  }
  sqlite3_backup* b = sqlite3_backup_init(dest, "main", db_, "main");
  int rc = b ? sqlite3_backup_step(b, -1) : SQLITE_ERROR;
  if (b) sqlite3_backup_finish(b);
  std::string m = rc == SQLITE_DONE ? "" : sqlite_message(dest);
  // The copy is a plain file (rollback journal), complete and synced before it takes the backup's name.
  if (m.empty() && sqlite3_exec(dest, "PRAGMA journal_mode=DELETE;", nullptr, nullptr, nullptr) != SQLITE_OK)
    m = sqlite_message(dest);
  sqlite3_close(dest);
  if (m.empty()) {
    const int fd = ::open(tmp.c_str(), O_RDONLY);
    if (fd < 0 || ::fsync(fd) != 0) m = std::strerror(errno);
    if (fd >= 0) ::close(fd);
  }
  std::error_code ec;
  if (m.empty()) std::filesystem::rename(tmp, to, ec);
  if (ec) m = ec.message();
  if (!m.empty()) {
    std::filesystem::remove(tmp, ec);
    return make_error("backup '" + to + "': " + m);
  }
  return {};
}

// The history's states and parameters, read from the file when first used
// (ObjectState::stored): its own read-only connection, so a read sees the file
// as last committed, whatever the store is writing. Keys: a state's id (> 0),
// or params_key(node) for a node's parameters.
class StoreSource final : public JsonSource {
 public:
  static constexpr std::int64_t params_key(std::int64_t node) { return -node; }
  static Result<std::shared_ptr<StoreSource>> open(const std::string& path) {
    sqlite3* db = nullptr;
    if (sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY | SQLITE_OPEN_NOMUTEX, nullptr) != SQLITE_OK) {
      const std::string m = sqlite_message(db);
      sqlite3_close(db);
      return make_error(m);
    }
    sqlite3_busy_timeout(db, 2000);
    auto source = std::shared_ptr<StoreSource>(new StoreSource(db, path));
    const std::pair<const char*, sqlite3_stmt**> statements[] = {
        {"SELECT object, kind FROM states WHERE id = ?", &source->state_},
        {"SELECT f.field, v.data FROM state_fields f LEFT JOIN vals v ON v.id = f.value WHERE f.state = ?",
         &source->fields_},
        {"SELECT p.field, v.data FROM node_params p LEFT JOIN vals v ON v.id = p.value WHERE p.node = ?",
         &source->params_}};
    for (const auto& [sql, out] : statements)
      if (sqlite3_prepare_v3(db, sql, -1, SQLITE_PREPARE_PERSISTENT, out, nullptr) != SQLITE_OK)
        return make_error(sqlite_message(db));
    return source;
  }
  ~StoreSource() override {
    for (sqlite3_stmt* s : {state_, fields_, params_}) sqlite3_finalize(s);
    sqlite3_close(db_);
  }
  Result<json> read(std::int64_t key) const override { return read(key, false); }
  // A state as the loader puts it into the document: its big arrays (samples,
  // points, knots...) still packed (packed_doubles.h), read by Document::put directly.
  Result<json> read_for_document(std::int64_t state) const { return read(state, true); }

 private:
  Result<json> read(std::int64_t key, bool packed) const {
    const std::string what = key < 0 ? "node " + std::to_string(-key) + "'s parameters" : "state " + std::to_string(key);
    auto fail = [&](const std::string& why) -> Result<json> {
      return make_error("'" + path_ + "': " + what + " cannot be read (" + why + ")");
    };
    json out = json::object();
    if (key > 0) {
      Bound q{state_};
      q.i64(1, key);
      if (q.step() != SQLITE_ROW) return fail("no such state");
      const auto* kind = reinterpret_cast<const char*>(sqlite3_column_text(state_, 1));
      const std::string kind_text =
          kind ? std::string(kind, static_cast<std::size_t>(sqlite3_column_bytes(state_, 1))) : std::string();
      if (!is_utf8(kind_text)) return fail("its kind is not UTF-8");
      out["id"] = static_cast<ObjectId>(sqlite3_column_int64(state_, 0));
      out["kind"] = kind_text;
    }
    Bound q{key > 0 ? fields_ : params_};
    q.i64(1, key > 0 ? key : -key);
    int rc;
    bool whole = false;  // a node's parameters that are not an object ('' field)
    while ((rc = q.step()) == SQLITE_ROW) {
      const auto* f = reinterpret_cast<const char*>(sqlite3_column_text(q.s, 0));
      const std::string field = f ? std::string(f, static_cast<std::size_t>(sqlite3_column_bytes(q.s, 0))) : "";
      if (!is_utf8(field)) return fail("a field name is not UTF-8");
      if (sqlite3_column_type(q.s, 1) == SQLITE_NULL) return fail("field '" + field + "' has no value");
      const auto* p = static_cast<const std::uint8_t*>(sqlite3_column_blob(q.s, 1));
      const bool keep_packed = packed && (field == "samples" || field == "cage" || field == "passage" ||
                                          field == "points" || field == "widths_mm" || field == "curve" ||
                                          field == "surface");
      auto v = decode_value(std::span<const std::uint8_t>(p, static_cast<std::size_t>(sqlite3_column_bytes(q.s, 1))),
                            what + " field '" + field + "'", keep_packed);
      if (!v) return fail(v.error().message);
      if (key < 0 && field.empty()) {
        out = std::move(*v);
        whole = true;
      } else if (!whole) {
        out[field] = std::move(*v);
      }
    }
    if (rc != SQLITE_DONE) return fail(sqlite_message(db_));
    return out;
  }

 public:
  // One read transaction around many reads (the loader's), rather than one a statement.
  void begin_reading() const { sqlite3_exec(db_, "BEGIN", nullptr, nullptr, nullptr); }
  void end_reading() const { sqlite3_exec(db_, "COMMIT", nullptr, nullptr, nullptr); }

 private:
  StoreSource(sqlite3* db, std::string path) : db_(db), path_(std::move(path)) {}
  sqlite3* db_;
  std::string path_;
  sqlite3_stmt* state_ = nullptr;
  sqlite3_stmt* fields_ = nullptr;
  sqlite3_stmt* params_ = nullptr;
};

Result<std::unique_ptr<DocumentStore>> DocumentStore::open(const std::string& path, Document& doc, History& history,
                                                           StoreLoad* load) {
  if (!std::filesystem::exists(path)) return make_error("'" + path + "' does not exist");
  if (!is_store_file(path)) return make_error("'" + path + "' is not a document database");
  auto opened = open_db(path, false);
  if (!opened) return make_error("'" + path + "' is damaged (" + opened.error().message + "); " + backups_beside(path));
  sqlite3* db = *opened;
  std::unique_ptr<DocumentStore> store(new DocumentStore(db, path, doc, history));
  const std::string damaged = "'" + path + "' is damaged (";
  auto broken = [&](const std::string& what) {
    return make_error(damaged + what + "); " + backups_beside(path));
  };
  auto pragma_int = [&](const char* sql, std::int64_t& out) {
    sqlite3_stmt* s = nullptr;
    const bool ok = sqlite3_prepare_v2(db, sql, -1, &s, nullptr) == SQLITE_OK && sqlite3_step(s) == SQLITE_ROW;
    if (ok) out = sqlite3_column_int64(s, 0);
    sqlite3_finalize(s);
    return ok;
  };
  std::int64_t version = 0, app = 0;
  if (!pragma_int("PRAGMA user_version", version) || !pragma_int("PRAGMA application_id", app))
    return broken(sqlite_message(db));
  if (app != kApplicationId) return make_error("'" + path + "' is an SQLite database, but not a Spatial Sketch document");
  if (version > kSchemaVersion)
    return make_error("'" + path + "' was written by a newer Spatial Sketch (schema " + std::to_string(version) +
                      ", this version reads " + std::to_string(kSchemaVersion) + "); it is left as it is");
  if (version < 1) return broken("no schema version");

  StoreLoad local;
  StoreLoad& out = load ? *load : local;
  // Every query below either succeeds or names what is broken.
  std::string failure;
  auto query = [&](const char* sql, auto&& row) {
    if (!failure.empty()) return;
    sqlite3_stmt* s = nullptr;
    if (sqlite3_prepare_v2(db, sql, -1, &s, nullptr) != SQLITE_OK) {
      failure = sqlite_message(db);
      return;
    }
    int rc;
    while ((rc = sqlite3_step(s)) == SQLITE_ROW) row(s);
    if (rc != SQLITE_DONE) failure = sqlite_message(db);
    sqlite3_finalize(s);
  };
  bool bad_text = false;  // a stored text that is not UTF-8 (the document's strings are dumped as JSON)
  auto text_at = [&bad_text](sqlite3_stmt* s, int k) {
    const auto* t = reinterpret_cast<const char*>(sqlite3_column_text(s, k));
    std::string out = t ? std::string(t, static_cast<std::size_t>(sqlite3_column_bytes(s, k))) : std::string();
    if (!is_utf8(out)) bad_text = true, out.clear();
    return out;
  };
  std::map<std::string, std::string> meta;
  query("SELECT key, value FROM meta", [&](sqlite3_stmt* s) { meta[text_at(s, 0)] = text_at(s, 1); });
  if (!failure.empty()) return broken(failure);
  if (meta["format"] != "spatial-sketch-document") return broken("its meta table does not say it is a document");

  // The hashes that find equal values and states when new ones are written (no data read).
  query("SELECT id, hash FROM vals", [&](sqlite3_stmt* s) {
    store->values_by_hash_[as_unsigned(sqlite3_column_int64(s, 1))].push_back(sqlite3_column_int64(s, 0));
  });
  query("SELECT id, hash FROM states", [&](sqlite3_stmt* s) {
    store->states_by_hash_[as_unsigned(sqlite3_column_int64(s, 1))].push_back(sqlite3_column_int64(s, 0));
  });
  if (!failure.empty()) return broken(failure);
  // Rows that refer to nothing, found now (by the indexes) rather than when the history is used.
  auto count = [&](const char* sql) {
    std::int64_t n = 0;
    query(sql, [&](sqlite3_stmt* s) { n = sqlite3_column_int64(s, 0); });
    return n;
  };
  if (count("SELECT count(*) FROM state_fields f LEFT JOIN vals v ON v.id = f.value WHERE v.id IS NULL") > 0)
    return broken("a state's field refers to a value that does not exist");
  const bool history_dangles =
      count("SELECT count(*) FROM node_params p LEFT JOIN vals v ON v.id = p.value WHERE v.id IS NULL") > 0 ||
      count("SELECT count(*) FROM changes c LEFT JOIN states s ON s.id = c.before "
            "WHERE c.before IS NOT NULL AND s.id IS NULL") > 0 ||
      count("SELECT count(*) FROM changes c LEFT JOIN states s ON s.id = c.after "
            "WHERE c.after IS NOT NULL AND s.id IS NULL") > 0;
  if (!failure.empty()) return broken(failure);
  // What the history's states and parameters are read from when first used (its own connection).
  auto source = StoreSource::open(path);
  if (!source) return broken(source.error().message);

  // The document: its settings and ids, the objects kept aside as damaged, then
  // each object's state read and put, one at a time.
  json header = json::object();
  std::uint64_t current = 0;
  try {
    if (meta.contains("document")) header = json::parse(meta["document"]);
    if (!header.is_object()) header = json::object();
    if (meta.contains("unknown_fields")) out.unknown_fields = json::parse(meta["unknown_fields"]);
    if (!out.unknown_fields.is_object()) out.unknown_fields = json::object();
    store->unknown_fields_ = out.unknown_fields;
    current = std::stoull(meta.contains("current_node") ? meta["current_node"] : "0");
  } catch (const std::exception& e) {
    return broken(std::string("its meta table: ") + e.what());
  }
  json damaged_objects = json::array();
  query("SELECT json FROM damaged ORDER BY seq", [&](sqlite3_stmt* s) {
    try {
      damaged_objects.push_back(json::parse(text_at(s, 0)));
    } catch (const json::exception&) {
      out.problems.push_back("a damaged object's text is not JSON; it is dropped");
    }
  });
  if (!failure.empty()) return broken(failure);
  header["objects"] = std::move(damaged_objects);
  if (Status s = doc.from_json(header, &out.problems); !s)
    return make_error("'" + path + "': " + s.error().message);
  std::vector<std::pair<ObjectId, std::int64_t>> object_rows;
  query("SELECT id, state FROM objects ORDER BY id", [&](sqlite3_stmt* s) {
    object_rows.emplace_back(static_cast<ObjectId>(sqlite3_column_int64(s, 0)), sqlite3_column_int64(s, 1));
  });
  if (!failure.empty()) return broken(failure);
  (*source)->begin_reading();
  for (const auto& [id, state] : object_rows) {
    auto object = (*source)->read_for_document(state);
    const std::string what = "object " + std::to_string(id);
    if (!object) {
      out.problems.push_back(what + ": " + object.error().message + "; it is left out");
      continue;
    }
    if (!(*object)["id"].is_number_unsigned() || (*object)["id"].get<ObjectId>() != id) {
      out.problems.push_back(what + " refers to another object's state; it is left out");
      continue;
    }
    doc.load_object(*object, what, &out.problems);
  }
  (*source)->end_reading();

  // The history: nodes in id order; their parameters and states stay in the
  // file until used (ObjectState::stored), each state shared by the nodes that refer to it.
  std::vector<HistoryNode> nodes;
  std::unordered_map<std::int64_t, std::size_t> node_index;
  const std::shared_ptr<const JsonSource> shared_source = *source;
  query("SELECT id, parent, command, name, merge_key, time_s, settings_before, settings_after FROM nodes ORDER BY id",
        [&](sqlite3_stmt* s) {
          HistoryNode n;
          n.id = static_cast<NodeId>(sqlite3_column_int64(s, 0));
          n.parent = static_cast<NodeId>(sqlite3_column_int64(s, 1));
          n.command = text_at(s, 2);
          n.params = StoredJson::stored(shared_source, StoreSource::params_key(sqlite3_column_int64(s, 0)));
          n.time_s = sqlite3_column_double(s, 5);
          if (sqlite3_column_type(s, 3) != SQLITE_NULL) n.name = text_at(s, 3);
          if (sqlite3_column_type(s, 4) != SQLITE_NULL) n.merge_key = text_at(s, 4);
          if (sqlite3_column_type(s, 6) != SQLITE_NULL) {
            try {
              n.delta.settings_before = json::parse(text_at(s, 6));
              n.delta.settings_after = json::parse(text_at(s, 7));
            } catch (const json::exception&) {
              if (failure.empty()) failure = "node " + std::to_string(sqlite3_column_int64(s, 0)) + "'s settings";
            }
          }
          node_index[sqlite3_column_int64(s, 0)] = nodes.size();
          nodes.push_back(std::move(n));
        });
  std::string missing = history_dangles ? "a parameter or a change refers to nothing" : "";
  std::unordered_map<std::int64_t, ObjectState> states;
  query("SELECT node, object, before, after FROM changes ORDER BY node, seq", [&](sqlite3_stmt* s) {
    const auto n = node_index.find(sqlite3_column_int64(s, 0));
    auto state = [&](int k) -> ObjectState {
      if (sqlite3_column_type(s, k) == SQLITE_NULL) return nullptr;
      const std::int64_t id = sqlite3_column_int64(s, k);
      return states.try_emplace(id, ObjectState::stored(shared_source, id)).first->second;
    };
    if (n == node_index.end()) {
      if (missing.empty()) missing = "a change of node " + std::to_string(sqlite3_column_int64(s, 0)) + " (no such node)";
      return;
    }
    nodes[n->second].delta.objects.push_back(
        {static_cast<ObjectId>(sqlite3_column_int64(s, 1)), state(2), state(3)});
  });
  if (!failure.empty()) return broken(failure);
  if (bad_text) return broken("a name or text in it is not UTF-8");
  states.clear();
  if (!missing.empty()) {
    out.problems.push_back("the history is damaged (" + missing + "); the document is loaded without its history");
    history = History();
  } else {
    auto h = History::from_nodes(std::move(nodes), current);
    if (h) {
      history = std::move(*h);
    } else {
      out.problems.push_back(h.error().message + "; the document is loaded without its history");
      history = History();
    }
  }
  store->parents_.assign(history.size() + 1, 0);
  for (NodeId n = 1; n <= history.size(); ++n) store->parents_[n] = history.node(n).parent;
  store->current_ = history.current();
  store->start_syncer();
  return store;
}

}  // namespace spatial::document::store
