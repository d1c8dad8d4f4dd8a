#include "engine/evolution/run_directory.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstring>
#include <string>
#include <system_error>
#include <vector>

#include <fmt/format.h>

#include "base/atomic_file.h"
#include "base/input_error.h"

namespace animat {
namespace {

namespace fs = std::filesystem;

bool is_checkpoint_name(std::string_view name) {
  constexpr std::string_view head = "checkpoint_", tail = ".yaml";
  if (name.size() < head.size() + 6 + tail.size()) return false;
  if (name.substr(0, head.size()) != head || name.substr(name.size() - tail.size()) != tail)
    return false;
  for (const char c : name.substr(head.size(), name.size() - head.size() - tail.size()))
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  return true;
}

}  // namespace

bool is_run_directory(const fs::path& dir) {
  std::error_code ec;
  return fs::is_regular_file(fs::symlink_status(dir / kRunMarker, ec));
}

RunLock RunLock::lock(int fd, const fs::path& dir) {
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    ::close(fd);
    if (err == EWOULDBLOCK)
      throw InputError(fmt::format(
          "{}: the run directory is in use by another animat process (one at a time); wait for "
          "it to end",
          dir.string()));
    throw InputError(
        fmt::format("{}: cannot lock {}: {}", dir.string(), kRunMarker, std::strerror(err)));
  }
  return RunLock(fd);
}

RunLock RunLock::acquire(const fs::path& dir) {
  if (!is_run_directory(dir))
    throw InputError(fmt::format("{}: not a run directory of animat evolve (no {} in it)",
                                 dir.string(), kRunMarker));
  const fs::path marker = dir / kRunMarker;
  const int fd = ::open(marker.c_str(), O_RDWR | O_CLOEXEC | O_NOFOLLOW);
  if (fd < 0)
    throw InputError(fmt::format("{}: cannot open: {}", marker.string(), std::strerror(errno)));
  return lock(fd, dir);
}

RunLock RunLock::create(const fs::path& dir) {
  std::error_code ec;
  // "runs/x/" and "runs/x/." name runs/x: its parent is runs.
  fs::path folder = dir.lexically_normal();
  if (!folder.has_filename()) folder = folder.parent_path();
  if (folder.has_parent_path()) fs::create_directories(folder.parent_path(), ec);
  if (::mkdir(dir.c_str(), 0777) != 0) {
    const int err = errno;
    if (err == EEXIST)
      throw InputError(
          fmt::format("{}: exists (created meanwhile by another process?)", dir.string()));
    throw InputError(fmt::format("{}: cannot create: {}", dir.string(), std::strerror(err)));
  }
  const fs::path marker = dir / kRunMarker;
  const int fd = ::open(marker.c_str(), O_RDWR | O_CREAT | O_EXCL | O_CLOEXEC | O_NOFOLLOW, 0644);
  if (fd < 0)
    throw InputError(fmt::format("{}: cannot create: {}", marker.string(), std::strerror(errno)));
  RunLock locked = lock(fd, dir);
  constexpr std::string_view text = "animat run directory (animat evolve); also its lock\n";
  if (::write(fd, text.data(), text.size()) != std::ssize(text))
    throw InputError(fmt::format("{}: cannot write: {}", marker.string(), std::strerror(errno)));
  return locked;
}

RunLock::~RunLock() {
  if (fd_ >= 0) ::close(fd_);  // closing releases the lock
}

bool is_run_file(std::string_view name) {
  return name == "experiment.yaml" || name == "generations.csv" || name == "champion.yaml" ||
         name == "evolve.log" || is_checkpoint_name(name);
}

int remove_run_files(const fs::path& dir, bool all_files) {
  std::error_code ec;
  std::vector<fs::path> doomed;
  for (const auto& f : fs::directory_iterator(dir, ec)) {
    const std::string name = f.path().filename().string();
    const std::string_view target = atomic_temp_target(name);
    const bool ours = (!target.empty() && is_run_file(target)) || (all_files && is_run_file(name));
    std::error_code type_ec;
    if (ours && f.symlink_status(type_ec).type() == fs::file_type::regular)
      doomed.push_back(f.path());
  }
  if (ec)
    throw InputError(
        fmt::format("{}: cannot list the run directory: {}", dir.string(), ec.message()));
  for (const fs::path& p : doomed)
    if (!fs::remove(p, ec) && ec)
      throw InputError(fmt::format("{}: cannot remove: {}", p.string(), ec.message()));
  return static_cast<int>(doomed.size());
}

}  // namespace animat
