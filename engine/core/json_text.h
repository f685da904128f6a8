#pragma once
// JSON from outside the program (documents, journals, edit scripts,
// calibration files, CLI arguments) is parsed here and nowhere else, so every
// loader shares one set of limits:
//   - nesting deeper than kMaxJsonDepth is refused before nlohmann::json
//     builds anything (a 100,000-level array would otherwise overflow the
//     stack in the recursive copy, compare and dump that follow a parse);
//   - a syntax error names the line and column.
// `what` names the input in messages ("'car.ssk'", "journal line 7", ...).
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "engine/core/result.h"

namespace spatial::core {

inline constexpr int kMaxJsonDepth = 64;

// The deepest nesting of arrays and objects in `text` (strings are skipped);
// stops counting at `limit` + 1. Never reads past the end of `text`.
int json_nesting_depth(std::string_view text, int limit = kMaxJsonDepth);

Result<nlohmann::json> parse_json_text(std::string_view text, const std::string& what, int max_depth = kMaxJsonDepth);

// Reads a whole file (binary); an error names the path. Files larger than
// `max_bytes` are refused with a message rather than read.
Result<std::string> read_text_file(const std::string& path, std::size_t max_bytes = std::size_t{1} << 31);

}  // namespace spatial::core
