#pragma once
// Contract checks: programmer errors, not user errors.
//
// SPATIAL_ASSERT(cond, message) is active in every build type. A failed check
// prints the condition, the message and the source location to stderr and
// aborts. Expected failures (bad files, missing devices, degenerate user data)
// must never use it: they are returned as spatial::Result values instead.
// (The location comes from __FILE__/__LINE__ rather than std::source_location,
// which clang 14 — used for the fuzz targets — cannot provide with libstdc++ 12.)
#include <string_view>

namespace spatial::core {

[[noreturn]] void contract_violation(std::string_view condition, std::string_view message, const char* file, int line);

}  // namespace spatial::core

#define SPATIAL_ASSERT(cond, message)                                            \
  do {                                                                           \
    if (!(cond)) [[unlikely]] {                                                  \
      ::spatial::core::contract_violation(#cond, (message), __FILE__, __LINE__); \
    }                                                                            \
  } while (false)
