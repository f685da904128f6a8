#pragma once
// Result<T>: the channel for expected failures (bad input, missing device,
// degenerate data). libstdc++ 12 has no std::expected, so this is a small one.
//
//   Result<Curve> r = fit(points);
//   if (!r) { log(r.error().message); return; }
//   use(*r);
//
// An Error carries a human-readable reason that names what was wrong. Accessing
// the value of a failed Result (or the error of a good one) is a contract
// violation and aborts with a message.
#include <string>
#include <type_traits>
#include <utility>
#include <variant>

#include "engine/core/assert.h"

namespace spatial {

struct Error {
  std::string message;
};

inline Error make_error(std::string message) { return Error{std::move(message)}; }

template <class T>
class [[nodiscard]] Result {
 public:
  Result(T value) : state_(std::in_place_index<0>, std::move(value)) {}      // NOLINT: implicit by design
  Result(Error error) : state_(std::in_place_index<1>, std::move(error)) {}  // NOLINT

  [[nodiscard]] bool ok() const { return state_.index() == 0; }
  explicit operator bool() const { return ok(); }

  T& value() & {
    SPATIAL_ASSERT(ok(), "value() of a failed Result: " + std::get<1>(state_).message);
    return std::get<0>(state_);
  }
  const T& value() const& {
    SPATIAL_ASSERT(ok(), "value() of a failed Result: " + std::get<1>(state_).message);
    return std::get<0>(state_);
  }
  T&& value() && {
    SPATIAL_ASSERT(ok(), "value() of a failed Result: " + std::get<1>(state_).message);
    return std::get<0>(std::move(state_));
  }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }
  T&& operator*() && { return std::move(*this).value(); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }

  [[nodiscard]] const Error& error() const {
    SPATIAL_ASSERT(!ok(), "error() of a successful Result");
    return std::get<1>(state_);
  }

 private:
  std::variant<T, Error> state_;
};

// Result<void>: success or an Error.
template <>
class [[nodiscard]] Result<void> {
 public:
  Result() = default;
  Result(Error error) : error_(std::move(error)), failed_(true) {}  // NOLINT

  [[nodiscard]] bool ok() const { return !failed_; }
  explicit operator bool() const { return ok(); }
  [[nodiscard]] const Error& error() const {
    SPATIAL_ASSERT(failed_, "error() of a successful Result");
    return error_;
  }

 private:
  Error error_;
  bool failed_ = false;
};

using Status = Result<void>;

}  // namespace spatial
