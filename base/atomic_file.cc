#include "base/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <memory>

#include <fmt/format.h>

#include "base/input_error.h"

namespace animat {
namespace {

constexpr std::string_view kTempInfix = ".tmp.";
constexpr std::size_t kTempSuffix = 6;  // mkstemp's XXXXXX

[[noreturn]] void fail(const std::filesystem::path& path, std::string_view what, int err) {
  throw InputError(fmt::format("{}: {}: {}", path.string(), what, std::strerror(err)));
}

void write_all(int fd, std::string_view content, const std::function<void()>& on_error) {
  for (std::size_t done = 0; done < content.size();) {
    const ssize_t w = ::write(fd, content.data() + done, content.size() - done);
    if (w < 0) {
      if (errno == EINTR) continue;
      on_error();
    }
    done += static_cast<std::size_t>(w);
  }
}

// A device, FIFO or socket is written to as it is: renaming over it would replace it.
void write_special(const std::filesystem::path& path, std::string_view content) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) fail(path, "cannot open", errno);
  write_all(fd, content, [&] {
    const int err = errno;
    ::close(fd);
    fail(path, "cannot write", err);
  });
  if (::close(fd) != 0) fail(path, "cannot close", errno);
}

// What the temporary file replaces: the path itself, or the regular file its links lead to.
// Returns an empty path when the target is not a regular file (written directly).
std::filesystem::path replaced_file(const std::filesystem::path& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    const int err = errno;
    struct stat lst {};
    if (err == ENOENT && ::lstat(path.c_str(), &lst) == 0 && S_ISLNK(lst.st_mode))
      throw InputError(fmt::format("{}: a symbolic link to a missing file", path.string()));
    if (err == ELOOP) fail(path, "cannot follow", err);
    return path;  // a new file (or a folder that fails below with its own reason)
  }
  if (S_ISDIR(st.st_mode))
    throw InputError(fmt::format("{}: is a folder, not a file", path.string()));
  if (!S_ISREG(st.st_mode)) return {};
  struct stat lst {};
  if (::lstat(path.c_str(), &lst) != 0 || !S_ISLNK(lst.st_mode)) return path;
  const std::unique_ptr<char, decltype(&std::free)> real(::realpath(path.c_str(), nullptr),
                                                         &std::free);
  if (!real) fail(path, "cannot resolve the symbolic link", errno);
  return real.get();
}

// The temporary files being written, for remove_pending_temp_files: fixed storage, so that a
// signal handler can read it.
constexpr int kSlotFree = 0, kSlotBusy = 1, kSlotSet = 2;
struct PendingSlot {
  std::atomic<int> state{kSlotFree};
  int dir_fd = AT_FDCWD;  // `path` is relative to it
  char path[4096];
};
PendingSlot pending_slots[8];

// Records a temporary file from its creation until it is renamed or removed.
class PendingTemp {
 public:
  PendingTemp() = default;
  PendingTemp(const PendingTemp&) = delete;
  PendingTemp& operator=(const PendingTemp&) = delete;
  ~PendingTemp() {
    if (slot_) slot_->state = kSlotFree;
  }
  // Creates the file with `open_it` (which returns its descriptor, or -1); `path` names it
  // relative to `dir_fd`.
  template <typename Open>
  int create(Open open_it, const std::string& path, int dir_fd = AT_FDCWD) {
    for (PendingSlot& s : pending_slots) {
      int expected = kSlotFree;
      if (path.size() < sizeof s.path && s.state.compare_exchange_strong(expected, kSlotBusy)) {
        slot_ = &s;
        break;
      }
    }
    const int fd = open_it();
    if (slot_ && fd >= 0) {
      std::memcpy(slot_->path, path.c_str(), path.size() + 1);
      slot_->dir_fd = dir_fd;
      slot_->state = kSlotSet;
    }
    return fd;
  }

 private:
  PendingSlot* slot_ = nullptr;
};

// Writes, syncs and closes `fd` (the temporary file `tmp`), renames it over `target` and syncs
// the folder `dir_fd` (both names relative to it; AT_FDCWD: `folder` is opened to sync it); on
// failure the temporary file is removed and InputError names `path`.
void finish_replace(const std::filesystem::path& path, int dir_fd, const std::string& target,
                    const std::string& tmp, int fd, std::string_view content,
                    const std::filesystem::path& folder = {}) {
  auto abandon = [&](std::string_view what) {
    const int err = errno;
    ::close(fd);
    ::unlinkat(dir_fd, tmp.c_str(), 0);
    fail(path, what, err);
  };
  write_all(fd, content, [&] { abandon("cannot write"); });
  if (::fchmod(fd, 0644) != 0) abandon("cannot set permissions");
  if (::fsync(fd) != 0) abandon("cannot fsync");
  if (::close(fd) != 0) {
    const int err = errno;
    ::unlinkat(dir_fd, tmp.c_str(), 0);
    fail(path, "cannot close", err);
  }
  if (::renameat(dir_fd, tmp.c_str(), dir_fd, target.c_str()) != 0) {
    const int err = errno;
    ::unlinkat(dir_fd, tmp.c_str(), 0);
    fail(path, "cannot rename the temporary file over it", err);
  }
  if (dir_fd != AT_FDCWD) {
    ::fsync(dir_fd);
    return;
  }
  const int dfd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}

// Reads the regular file open as `fd` (closed here) named `path`, at most max_bytes.
std::string read_descriptor(int fd, const std::filesystem::path& path, std::size_t max_bytes) {
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0) fail(path, "cannot read", errno);
  if (!S_ISREG(st.st_mode)) throw InputError(fmt::format("{}: not a regular file", path.string()));
  const auto too_big = [&](std::uintmax_t size) {
    return InputError(fmt::format("{}:1:1: file: {} bytes is more than the limit of {}",
                                  path.string(), size, max_bytes));
  };
  if (static_cast<std::uintmax_t>(st.st_size) > max_bytes) throw too_big(st.st_size);
  // Read at most one byte past the limit: a file that grew meanwhile is still refused.
  std::string text;
  char buf[1 << 16];
  while (text.size() <= max_bytes) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail(path, "cannot read", errno);
    }
    if (n == 0) break;
    text.append(buf, static_cast<std::size_t>(n));
  }
  if (text.size() > max_bytes) throw too_big(text.size());
  return text;
}

}  // namespace

std::string_view atomic_temp_target(std::string_view file_name) {
  const std::size_t fixed = 1 + kTempInfix.size() + kTempSuffix;
  if (file_name.size() <= fixed || file_name[0] != '.') return {};
  const std::size_t infix = file_name.size() - kTempSuffix - kTempInfix.size();
  if (file_name.substr(infix, kTempInfix.size()) != kTempInfix) return {};
  for (const char c : file_name.substr(file_name.size() - kTempSuffix))
    if (!std::isalnum(static_cast<unsigned char>(c))) return {};
  return file_name.substr(1, infix - 1);
}

void write_file_atomic(const std::filesystem::path& path, std::string_view content) {
  const std::filesystem::path target = replaced_file(path);
  if (target.empty()) return write_special(path, content);
  const std::filesystem::path dir = target.has_parent_path() ? target.parent_path() : ".";
  std::string tmpl =
      (dir / fmt::format(".{}{}XXXXXX", target.filename().string(), kTempInfix)).string();
  PendingTemp pending;
  const int fd = pending.create([&] { return ::mkstemp(tmpl.data()); }, tmpl);
  if (fd < 0) fail(path, "cannot create a temporary file beside it", errno);
  finish_replace(path, AT_FDCWD, target.string(), tmpl, fd, content, dir);
}

void replace_file_at(int dir_fd, const std::string& name, const std::string& temp_name,
                     std::string_view content, const std::filesystem::path& shown) {
  PendingTemp pending;
  const int fd = pending.create(
      [&] {
        return ::openat(dir_fd, temp_name.c_str(),
                        O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0600);
      },
      temp_name, dir_fd);
  if (fd < 0) fail(shown.parent_path() / temp_name, "cannot create the temporary file", errno);
  finish_replace(shown, dir_fd, name, temp_name, fd, content);
}

std::string read_file_at(int dir_fd, const std::string& name, const std::filesystem::path& shown,
                         std::size_t max_bytes) {
  const int fd = ::openat(dir_fd, name.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    if (errno == ENOENT) throw InputError(fmt::format("{}: no such file", shown.string()));
    fail(shown, "cannot open", errno);
  }
  return read_descriptor(fd, shown, max_bytes);
}

void remove_pending_temp_files() noexcept {
  for (PendingSlot& slot : pending_slots)
    if (slot.state.load() == kSlotSet) ::unlinkat(slot.dir_fd, slot.path, 0);
}

void check_output_file(const std::filesystem::path& path) {
  if (path.empty()) return;
  const std::filesystem::path target = replaced_file(path);  // refuses folders and dead links
  if (target.empty()) return;                                // a device or FIFO, written as is
  const std::filesystem::path dir = target.has_parent_path() ? target.parent_path() : ".";
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec))
    throw InputError(fmt::format("{}: its folder {} does not exist", path.string(), dir.string()));
  if (::access(dir.c_str(), W_OK | X_OK) != 0)
    fail(path, fmt::format("cannot write in its folder {}", dir.string()), errno);
}

void check_output_dir(const std::filesystem::path& dir) {
  if (dir.empty()) return;
  std::error_code ec;
  std::filesystem::path p = std::filesystem::absolute(dir, ec).lexically_normal();
  if (!p.has_filename()) p = p.parent_path();
  const std::filesystem::file_status st = std::filesystem::status(p, ec);
  if (std::filesystem::exists(st) && !std::filesystem::is_directory(st))
    throw InputError(fmt::format("{}: exists and is not a folder", dir.string()));
  while (!std::filesystem::exists(std::filesystem::status(p, ec)) && p.has_parent_path() &&
         p != p.parent_path()) {
    if (std::filesystem::exists(std::filesystem::symlink_status(p, ec)))
      throw InputError(
          fmt::format("{}: cannot create the output folder: {} is a symbolic link "
                      "to nothing (or a loop of links)",
                      dir.string(), p.string()));
    p = p.parent_path();  // the nearest folder that exists: the rest is made in it
  }
  if (!std::filesystem::is_directory(p, ec))
    throw InputError(fmt::format("{}: cannot create the output folder: {} is not a folder",
                                 dir.string(), p.string()));
  if (::access(p.c_str(), W_OK | X_OK) != 0)
    fail(dir, fmt::format("cannot write in {}", p.string()), errno);
}

void check_output_files(const std::filesystem::path& dir,
                        std::initializer_list<std::string> names) {
  check_output_dir(dir);
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) return;  // made new: nothing in it clashes
  for (const std::string& name : names) check_output_file(dir / name);
}

void create_output_dir(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    throw InputError(fmt::format("{}: cannot create the output folder: {}", dir.string(),
                                 ec ? ec.message() : "not a folder"));
}

std::string read_file(const std::filesystem::path& path, std::size_t max_bytes) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
    throw InputError(fmt::format("{}: no such file", path.string()));
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(fmt::format("{}: not a regular file", path.string()));
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) fail(path, "cannot open", errno);
  return read_descriptor(fd, path, max_bytes);
}

}  // namespace animat
