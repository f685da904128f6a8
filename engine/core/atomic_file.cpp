#include "engine/core/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace spatial::core {

namespace {

std::string folder_of(const std::string& path) {
  const std::filesystem::path p(path);
  return p.has_parent_path() ? p.parent_path().string() : ".";
}

Status fsync_folder(const std::string& folder) {
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd < 0) return make_error("cannot open the folder '" + folder + "': " + std::strerror(errno));
  const int rc = ::fsync(fd);
  ::close(fd);
  if (rc != 0) return make_error("cannot sync the folder '" + folder + "': " + std::strerror(errno));
  return {};
}

}  // namespace

Status write_file_atomically(const std::string& path, std::string_view bytes, const AtomicWriteOptions& options) {
  const std::string tmp = path + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return make_error("cannot write '" + tmp + "': " + std::strerror(errno));
  std::size_t done = 0;
  while (done < bytes.size()) {
    const long n = options.write_fn ? options.write_fn(fd, bytes.data() + done, bytes.size() - done)
                                    : static_cast<long>(::write(fd, bytes.data() + done, bytes.size() - done));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::string why = n < 0 ? std::strerror(errno) : "nothing written";
      ::close(fd);
      ::unlink(tmp.c_str());
      return make_error("cannot write '" + path + "': " + why + " (the previous version is untouched)");
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) {
    const std::string why = std::strerror(errno);
    ::close(fd);
    ::unlink(tmp.c_str());
    return make_error("cannot write '" + path + "': " + why + " (the previous version is untouched)");
  }
  ::close(fd);
  // Keep the previous version: FILE.bak1 .. FILE.bakN, newest first. A hard
  // link keeps FILE in place until the rename below replaces it atomically.
  if (options.backups > 0 && std::filesystem::exists(path)) {
    std::error_code ec;
    std::filesystem::remove(path + ".bak" + std::to_string(options.backups), ec);
    for (int k = options.backups - 1; k >= 1; --k)
      std::filesystem::rename(path + ".bak" + std::to_string(k), path + ".bak" + std::to_string(k + 1), ec);
    if (::link(path.c_str(), (path + ".bak1").c_str()) != 0) std::filesystem::copy_file(path, path + ".bak1", ec);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    ::unlink(tmp.c_str());
    return make_error("cannot replace '" + path + "': " + why + " (the previous version is untouched)");
  }
  return fsync_folder(folder_of(path));
}

}  // namespace spatial::core
