#include "engine/core/json_text.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

namespace spatial::core {
namespace {

// 1-based line and column of byte `offset` in `text`.
std::string position_of(std::string_view text, std::size_t offset) {
  std::size_t line = 1, column = 1;
  for (std::size_t k = 0; k < offset && k < text.size(); ++k) {
    if (text[k] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

// The offset at which nesting first exceeds `limit`, or npos.
std::size_t first_too_deep(std::string_view text, int limit, int& deepest) {
  int depth = 0;
  deepest = 0;
  bool in_string = false;
  for (std::size_t k = 0; k < text.size(); ++k) {
    const char c = text[k];
    if (in_string) {
      if (c == '\\') {
        ++k;  // the escaped character, whatever it is
      } else if (c == '"') {
        in_string = false;
      }
      continue;
    }
    if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > deepest) deepest = depth;
      if (depth > limit) return k;
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return std::string_view::npos;
}

}  // namespace

int json_nesting_depth(std::string_view text, int limit) {
  int deepest = 0;
  (void)first_too_deep(text, limit, deepest);
  return deepest;
}

Result<nlohmann::json> parse_json_text(std::string_view text, const std::string& what, int max_depth) {
  int deepest = 0;
  if (const std::size_t at = first_too_deep(text, max_depth, deepest); at != std::string_view::npos)
    return make_error(what + " nests arrays and objects deeper than " + std::to_string(max_depth) + " levels (at " +
                      position_of(text, at) + "); refused");
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    return make_error(what + " is not valid JSON at " + position_of(text, e.byte > 0 ? e.byte - 1 : 0) + " (" +
                      e.what() + ")");
  } catch (const nlohmann::json::exception& e) {
    return make_error(what + " is not valid JSON (" + std::string(e.what()) + ")");
  }
}

Result<std::string> read_text_file(const std::string& path, std::size_t max_bytes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return make_error("cannot open '" + path + "': " + std::strerror(errno));
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  in.seekg(0, std::ios::beg);
  if (size > 0 && static_cast<std::size_t>(size) > max_bytes)
    return make_error("'" + path + "' is " + std::to_string(size) + " bytes, more than the " +
                      std::to_string(max_bytes) + " this reader accepts");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) return make_error("cannot read '" + path + "'");
  return buffer.str();
}

}  // namespace spatial::core
