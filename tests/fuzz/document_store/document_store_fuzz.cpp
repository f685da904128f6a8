// libFuzzer target for the .ssk database loader (game/document/store): a
// well-formed document database with a short session in it, then damaged the
// way a disk, a bug or a hand with `sqlite3` could: rows rewritten (wrong
// values, wrong references, NULLs, blobs of any bytes), rows deleted, the
// schema's tables dropped, the file's bytes overwritten or cut. Opening it
// must give a document (with its problems listed) or an error naming the
// file, never a crash, a hang or undefined behaviour; what opens must
// serialise and undo safely.
//
// Input: a sequence of operations, each a selector byte and its operands.
#include <sqlite3.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "game/document/editor.h"
#include "game/document/store/document_store.h"

namespace {

using nlohmann::json;
namespace store = spatial::document::store;

// The template database's bytes (made once).
const std::string& template_bytes() {
  static const std::string bytes = [] {
    const std::string path = "/tmp/spatial_store_fuzz_template_" + std::to_string(::getpid()) + ".ssk";
    for (const char* s : {"", "-wal", "-shm"}) std::filesystem::remove(path + s);
    {
      spatial::ecs::Registry reg;
      spatial::document::Document doc(reg);
      spatial::document::Editor editor(doc);
      auto st = store::DocumentStore::create(path, doc, editor.history());
      if (!st) std::abort();
      editor.set_observer(st->get());
      json samples = json::array();
      for (int k = 0; k < 12; ++k) samples.push_back({k / 120.0, 3.0 * k, 0.5 * k, 1.5, 1.0, 0.0, 0.0, 0.0});
      (void)editor.execute("stroke.draw", {{"samples", samples}});
      auto c = editor.execute("curve.create", {{"points", {{0, 0, 0}, {10, 5, 0}, {20, 0, 3}}}});
      if (c && !c->created.empty()) {
        for (int k = 0; k < 3; ++k)
          (void)editor.execute("curve.move_point",
                               {{"curve", c->created[0]}, {"index", 1}, {"position", {10, 6 + k, 0}}}, "drag");
      }
      (void)editor.undo();
      (void)editor.execute("mirror.toggle", json::object());
      (void)editor.name(editor.history().current(), "b");
    }
    std::ifstream in(path, std::ios::binary);
    std::string b((std::istreambuf_iterator<char>(in)), {});
    for (const char* s : {"", "-wal", "-shm"}) std::filesystem::remove(path + s);
    return b;
  }();
  return bytes;
}

const char* const kTables[] = {"meta", "vals", "states", "state_fields", "objects", "nodes", "node_params", "changes", "damaged"};
const char* const kColumns[][8] = {
    {"key", "value"},
    {"id", "hash", "data"},
    {"id", "object", "kind", "hash"},
    {"state", "field", "value"},
    {"id", "state"},
    {"id", "parent", "command", "name", "merge_key", "time_s", "settings_before", "settings_after"},
    {"node", "field", "value"},
    {"node", "seq", "object", "before", "after"},
    {"seq", "json"},
};
const int kColumnCount[] = {2, 3, 4, 3, 2, 8, 3, 5, 2};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = "/tmp/spatial_store_fuzz_" + std::to_string(::getpid()) + ".ssk";
  for (const char* s : {"", "-wal", "-shm"}) std::filesystem::remove(path + s);
  std::size_t at = 0;
  auto next = [&]() -> std::uint8_t { return at < size ? data[at++] : 0; };
  std::vector<std::pair<std::size_t, std::uint8_t>> byte_edits;
  std::size_t cut = 0;
  {
    std::ofstream(path, std::ios::binary) << template_bytes();
    sqlite3* db = nullptr;
    if (sqlite3_open(path.c_str(), &db) != SQLITE_OK) {
      sqlite3_close(db);
      return 0;
    }
    while (at < size) {
      const std::uint8_t op = next();
      const int t = next() % 9;
      const std::string table = kTables[t];
      const std::string column = kColumns[t][next() % kColumnCount[t]];
      const int row = next() % 8;
      std::string sql;
      sqlite3_stmt* s = nullptr;
      switch (op % 6) {
        case 0:  // a cell takes an integer
          sql = "UPDATE " + table + " SET " + column + " = ?1 WHERE rowid IN (SELECT rowid FROM " + table +
                " LIMIT 1 OFFSET " + std::to_string(row) + ")";
          break;
        case 1:  // a cell takes bytes
        case 2:  // a cell takes text
          sql = "UPDATE " + table + " SET " + column + " = ?2 WHERE rowid IN (SELECT rowid FROM " + table +
                " LIMIT 1 OFFSET " + std::to_string(row) + ")";
          break;
        case 3:  // a cell becomes NULL
          sql = "UPDATE " + table + " SET " + column + " = NULL WHERE rowid IN (SELECT rowid FROM " + table +
                " LIMIT 1 OFFSET " + std::to_string(row) + ")";
          break;
        case 4:  // a row goes
          sql = "DELETE FROM " + table + " WHERE rowid IN (SELECT rowid FROM " + table + " LIMIT 1 OFFSET " +
                std::to_string(row) + ")";
          if (next() % 16 == 0) sql = "DROP TABLE " + table;
          break;
        default:  // the file's bytes, after SQLite is done with it
          byte_edits.emplace_back((std::size_t(next()) << 8 | next()) * 7, next());
          if (next() % 8 == 0) cut = (std::size_t(next()) << 8 | next()) * 13;
          continue;
      }
      if (sqlite3_prepare_v2(db, sql.c_str(), -1, &s, nullptr) == SQLITE_OK) {
        const std::int64_t iv = static_cast<std::int8_t>(next()) * (1 + next());
        const std::size_t n = std::min<std::size_t>(next() % 24, size - at);
        const std::string bytes(reinterpret_cast<const char*>(data + at), n);
        at += n;
        sqlite3_bind_int64(s, 1, iv);
        if (op % 6 == 1)
          sqlite3_bind_blob(s, 2, bytes.data(), static_cast<int>(bytes.size()), SQLITE_TRANSIENT);
        else
          sqlite3_bind_text(s, 2, bytes.data(), static_cast<int>(bytes.size()), SQLITE_TRANSIENT);
        (void)sqlite3_step(s);
      }
      sqlite3_finalize(s);
    }
    sqlite3_close(db);
  }
  if (!byte_edits.empty() || cut > 0) {
    std::string bytes;
    {
      std::ifstream in(path, std::ios::binary);
      bytes.assign((std::istreambuf_iterator<char>(in)), {});
    }
    for (const auto& [where, value] : byte_edits)
      if (!bytes.empty()) bytes[where % bytes.size()] = static_cast<char>(value);
    if (cut > 0 && cut < bytes.size()) bytes.resize(cut);
    std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
  }
  {
    spatial::ecs::Registry reg;
    spatial::document::Document doc(reg);
    spatial::document::History history;
    store::StoreLoad load;
    auto opened = store::DocumentStore::open(path, doc, history, &load);
    if (opened) {
      (void)doc.to_json().dump();
      for (int k = 0; k < 3 && history.can_undo(); ++k) (void)history.undo(doc);
      (void)doc.hash();
    }
  }
  for (const char* s : {"", "-wal", "-shm"}) std::filesystem::remove(path + s);
  return 0;
}
