#pragma once
// Contract checks: programmer errors, not user errors.
//
// SPATIAL_ASSERT(cond, message) is active in every build type. A failed check
// prints the condition, the message and the source location to stderr and
// aborts. Expected failures (bad files, missing devices, degenerate user data)
// must never use it: they are returned as spatial::Result values instead.
#include <source_location>
#include <string_view>

namespace spatial::core {

[[noreturn]] void contract_violation(std::string_view condition, std::string_view message,
                                     std::source_location where = std::source_location::current());

}  // namespace spatial::core

#define SPATIAL_ASSERT(cond, message)                        \
  do {                                                       \
    if (!(cond)) [[unlikely]] {                              \
      ::spatial::core::contract_violation(#cond, (message)); \
    }                                                        \
  } while (false)
