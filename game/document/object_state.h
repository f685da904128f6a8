#pragma once
// ObjectState: an object's JSON at one moment, immutable and shared.
#include <cstddef>
#include <memory>
#include <nlohmann/json.hpp>
#include <utility>

namespace spatial::document {

// An object's JSON at one moment, immutable and shared: the nodes of a
// history that refer to one state (a node's after, the next node's before,
// the states a document database loads once) hold one copy of it. Null: the
// object does not exist.
class ObjectState {
 public:
  ObjectState() = default;
  ObjectState(std::nullptr_t) {}  // NOLINT: "no object", as JSON null
  ObjectState(nlohmann::json j)   // NOLINT: a state from its JSON
      : p_(j.is_null() ? nullptr : std::make_shared<const nlohmann::json>(std::move(j))) {}
  explicit ObjectState(std::shared_ptr<const nlohmann::json> shared) : p_(std::move(shared)) {
    if (p_ && p_->is_null()) p_.reset();
  }
  [[nodiscard]] bool is_null() const { return !p_; }
  [[nodiscard]] const nlohmann::json& json() const {
    static const nlohmann::json null;
    return p_ ? *p_ : null;
  }
  [[nodiscard]] const std::shared_ptr<const nlohmann::json>& shared() const { return p_; }
  bool operator==(const ObjectState& o) const { return p_ == o.p_ || (p_ && o.p_ && *p_ == *o.p_); }

 private:
  std::shared_ptr<const nlohmann::json> p_;
};

}  // namespace spatial::document
