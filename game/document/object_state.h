#pragma once
// ObjectState: an object's JSON at one moment (or a history node's
// parameters), immutable and shared, and possibly not read yet.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <utility>

#include "engine/core/result.h"

namespace spatial::document {

// Where JSON that was not read yet comes from: the document database reads a
// history's states and parameters only when they are first used (undo, redo,
// an export), so opening a long history costs only its current objects.
class JsonSource {
 public:
  virtual ~JsonSource() = default;
  // The JSON stored under `key` (a state's id, a node's parameters: the
  // source's own numbering); an error when it cannot be read any more (the
  // file damaged since it was opened).
  virtual Result<nlohmann::json> read(std::int64_t key) const = 0;
  // A hash of what read(key) gives, if the source knows one without reading
  // (Document::state's captured objects): two states whose fingerprints
  // differ are different, without making either's JSON.
  virtual std::optional<std::uint64_t> fingerprint(std::int64_t) const { return std::nullopt; }
  // Whether a state lets go of its source once read (a captured copy of
  // components: the JSON replaces it), rather than keep it (a file).
  virtual bool dropped_once_read() const { return false; }
};

// What ObjectState::json() throws when its source cannot read it: the callers
// that apply or write history (apply_delta, the exports, the store) catch it
// and refuse with its message, changing nothing.
class UnreadableState : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// An object's JSON at one moment, immutable and shared: the nodes of a
// history that refer to one state (a node's after, the next node's before,
// the states a document database loads) hold one copy of it. Null: the
// object does not exist. A stored state (ObjectState::stored) is read from
// its source at the first json() and then kept by every copy.
class ObjectState {
 public:
  ObjectState() = default;
  ObjectState(std::nullptr_t) {}  // NOLINT: "no object", as JSON null
  ObjectState(nlohmann::json j)   // NOLINT: a state from its JSON
      : p_(j.is_null() ? nullptr : std::make_shared<const nlohmann::json>(std::move(j))) {}
  explicit ObjectState(std::shared_ptr<const nlohmann::json> shared) : p_(std::move(shared)) {
    if (p_ && p_->is_null()) p_.reset();
  }
  // A state still in `source` under `key`, read when first used.
  static ObjectState stored(std::shared_ptr<const JsonSource> source, std::int64_t key) {
    ObjectState s;
    const std::optional<std::uint64_t> fingerprint = source->fingerprint(key);
    s.lazy_ = std::make_shared<Lazy>(Lazy{std::move(source), key, nullptr, fingerprint});
    return s;
  }
  [[nodiscard]] bool is_null() const { return !p_ && !lazy_; }
  // Whether it is still only in its source (not read yet).
  [[nodiscard]] bool unread() const { return lazy_ && !lazy_->value; }
  // The source and key of a stored state (null source: not a stored one).
  [[nodiscard]] std::pair<const JsonSource*, std::int64_t> stored_at() const {
    return lazy_ ? std::pair<const JsonSource*, std::int64_t>{lazy_->source.get(), lazy_->key}
                 : std::pair<const JsonSource*, std::int64_t>{nullptr, 0};
  }
  // Its JSON (JSON null for no object); a stored one is read now if it was
  // not yet (throws UnreadableState when it cannot be).
  [[nodiscard]] const nlohmann::json& json() const {
    static const nlohmann::json null;
    if (p_) return *p_;
    if (!lazy_) return null;
    return *resolve();
  }
  [[nodiscard]] std::shared_ptr<const nlohmann::json> shared() const {
    if (lazy_) return resolve();
    return p_;
  }
  bool operator==(const ObjectState& o) const {
    if (p_ == o.p_ && lazy_ == o.lazy_) return true;
    if (is_null() || o.is_null()) return is_null() == o.is_null();
    if (lazy_ && o.lazy_ && lazy_->source && lazy_->source == o.lazy_->source && lazy_->key == o.lazy_->key)
      return true;
    if (lazy_ && o.lazy_ && lazy_->fingerprint && o.lazy_->fingerprint &&
        *lazy_->fingerprint != *o.lazy_->fingerprint)  // by fingerprints first (a drag's frames)
      return false;
    return json() == o.json();
  }

 private:
  struct Lazy {
    std::shared_ptr<const JsonSource> source;
    std::int64_t key = 0;
    std::shared_ptr<const nlohmann::json> value;  // once read
    std::optional<std::uint64_t> fingerprint;     // the source's, kept after it is let go
  };
  const std::shared_ptr<const nlohmann::json>& resolve() const {
    if (!lazy_->value) {
      auto v = lazy_->source->read(lazy_->key);
      if (!v) throw UnreadableState(v.error().message);
      lazy_->value = std::make_shared<const nlohmann::json>(std::move(*v));
      if (lazy_->source->dropped_once_read()) lazy_->source.reset();
    }
    return lazy_->value;
  }
  std::shared_ptr<const nlohmann::json> p_;
  std::shared_ptr<Lazy> lazy_;  // shared by the copies, so one read serves them all
};

// The same, for a history node's parameters (read when first used, too).
using StoredJson = ObjectState;

}  // namespace spatial::document
