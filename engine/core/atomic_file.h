#pragma once
// Writing a file so that it is always either the complete old or the
// complete new version, whatever happens when: the bytes go to FILE.tmp
// (written and fsync'ed), the previous version is kept as FILE.bak1 (older
// ones shift to .bak2 ...), FILE.tmp is renamed over FILE and the folder is
// fsync'ed. On failure FILE is untouched and the error says why. Used for
// documents, calibration files and exports.
#include <functional>
#include <string>
#include <string_view>

#include "engine/core/result.h"

namespace spatial::core {

struct AtomicWriteOptions {
  int backups = 3;
  // For tests: the write(2) used for the file's bytes (simulate a full disk).
  std::function<long(int fd, const void* data, unsigned long size)> write_fn = {};
};

Status write_file_atomically(const std::string& path, std::string_view bytes, const AtomicWriteOptions& options = {});

}  // namespace spatial::core
