#include "engine/core/assert.h"

#include <cstdio>
#include <cstdlib>
#include <string>

namespace spatial::core {

void contract_violation(std::string_view condition, std::string_view message, const char* file, int line) {
  std::string text = std::string(file) + ":" + std::to_string(line) + ": contract violated: " + std::string(message) +
                     " [" + std::string(condition) + "]\n";
  std::fputs(text.c_str(), stderr);
  std::fflush(stderr);
  std::abort();
}

}  // namespace spatial::core
