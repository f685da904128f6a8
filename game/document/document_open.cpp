#include "game/document/document_open.h"

#include <filesystem>

namespace spatial::document {

namespace fs = std::filesystem;

Status rotate_backups(store::DocumentStore& store, int keep) {
  std::error_code ec;
  const std::string base = store.path() + ".bak";
  for (int k = keep - 1; k >= 1; --k) {
    const std::string from = base + std::to_string(k), to = base + std::to_string(k + 1);
    if (fs::exists(from, ec)) fs::rename(from, to, ec);
    if (ec) return make_error("backup: moving '" + from + "' to '" + to + "': " + ec.message());
  }
  return store.backup(base + "1");
}

Result<OpenedDocument> open_database(const std::string& path, Document& doc, History& history) {
  OpenedDocument out;
  std::error_code ec;
  // Nothing there, or an empty file (`touch new.ssk`): a new document.
  if (!fs::exists(path, ec) || (fs::is_regular_file(path, ec) && fs::file_size(path, ec) == 0)) {
    fs::remove(path, ec);
    doc.clear();
    history = History();
    auto created = store::DocumentStore::create(path, doc, history);
    if (!created) return created.error();
    out.store = std::move(*created);
    out.created = true;
    return out;
  }
  if (!store::is_store_file(path))
    return make_error("'" + path + "' is a document of version 1 (JSON); it is read and migrated first");
  store::StoreLoad load;
  auto opened = store::DocumentStore::open(path, doc, history, &load);
  if (!opened) return opened.error();
  out.store = std::move(*opened);
  out.problems = std::move(load.problems);
  out.unknown_fields = std::move(load.unknown_fields);
  if (!out.problems.empty()) {
    // What could not be read stays in the backup; the file is made consistent again.
    if (Status s = rotate_backups(*out.store); !s)
      return make_error("'" + path + "' has damaged parts and could not be backed up before repairing it (" +
                        s.error().message + "); it is left as it is");
    out.backup = path + ".bak1";
    if (Status s = out.store->rewrite(out.unknown_fields); !s) return s.error();
  }
  return out;
}

Status write_database(const std::string& path, const Document& doc, const History& history,
                      const nlohmann::json& unknown_fields) {
  const std::string tmp = path + ".tmp";
  std::error_code ec;
  for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(tmp + suffix, ec);
  {
    auto created = store::DocumentStore::create(tmp, doc, history, unknown_fields);
    if (!created) return created.error();
    if (!(*created)->error().empty()) return make_error((*created)->error());
  }  // closed: checkpointed into one file, synced
  fs::rename(tmp, path, ec);
  if (ec) return make_error("'" + path + "': " + ec.message());
  for (const char* suffix : {"-wal", "-shm"}) fs::remove(path + suffix, ec);  // an older database's
  return {};
}

Result<OpenedDocument> migrate_to_database(const std::string& path, Document& doc, History& history,
                                           const nlohmann::json& unknown_fields) {
  std::error_code ec;
  std::string kept = path + ".v1.json";
  for (int k = 2; fs::exists(kept, ec); ++k) kept = path + ".v1." + std::to_string(k) + ".json";
  // The database is complete beside the original before the original moves.
  const std::string tmp = path + ".tmp";
  for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(tmp + suffix, ec);
  {
    auto created = store::DocumentStore::create(tmp, doc, history, unknown_fields);
    if (!created) return make_error("migrating '" + path + "' to a database: " + created.error().message);
  }
  fs::rename(path, kept, ec);
  if (ec) return make_error("migrating '" + path + "': keeping the original as '" + kept + "': " + ec.message());
  fs::rename(tmp, path, ec);
  if (ec) {
    std::error_code back;
    fs::rename(kept, path, back);
    return make_error("migrating '" + path + "': " + ec.message() + "; the original is left as it was");
  }
  OpenedDocument out;
  // Reopened under its own name (the database's log is named after the file), so the
  // store follows this document from here on; `doc` and `history` are read back from it.
  auto opened = store::DocumentStore::open(path, doc, history);
  if (!opened) return opened.error();
  out.store = std::move(*opened);
  out.unknown_fields = unknown_fields;
  out.original_kept = kept;
  return out;
}

}  // namespace spatial::document
