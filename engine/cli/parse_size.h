#pragma once
// "WxH" option values (window and image sizes in pixels, screen sizes in mm):
// two numbers separated by 'x' and nothing else. Range checks and the message
// naming the option stay with the subcommand.
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>

namespace spatial::cli {

inline std::optional<std::pair<double, double>> parse_size(std::string_view text) {
  std::istringstream in{std::string(text)};
  double w = 0.0, h = 0.0;
  char x = 0;
  if (!(in >> w >> x >> h) || x != 'x' || in.peek() != std::char_traits<char>::eof()) return std::nullopt;
  return std::pair{w, h};
}

}  // namespace spatial::cli
