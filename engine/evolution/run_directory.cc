#include "engine/evolution/run_directory.h"

#include <dirent.h>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <random>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "base/atomic_file.h"
#include "base/input_error.h"

namespace animat {
namespace {

namespace fs = std::filesystem;

constexpr std::string_view kMarkerHead = "animat run directory (animat evolve); also its lock\n";
constexpr std::string_view kCreatedKey = "created:", kTemporaryKey = "temporary:";

// Six letters and digits naming this process's temporary files (".NAME.tmp.SUFFIX"); not part of
// any result, so not from the run's seed.
std::string random_suffix() {
  static constexpr std::string_view alphabet =
      "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
  std::random_device device;
  std::string s(6, 'a');
  for (char& c : s) c = alphabet[device() % alphabet.size()];
  return s;
}

// What is at `name` of the folder `dir_fd` (links not followed): 0 nothing, 1 a regular file,
// -1 anything else.
int kind_at(int dir_fd, const std::string& name) {
  struct stat st {};
  if (::fstatat(dir_fd, name.c_str(), &st, AT_SYMLINK_NOFOLLOW) != 0) return 0;
  return S_ISREG(st.st_mode) ? 1 : -1;
}

// The names in the folder `dir_fd`, "." and ".." left out; InputError naming `shown` when it
// cannot be listed.
std::vector<std::string> names_in(int dir_fd, const fs::path& shown) {
  const int fd = ::openat(dir_fd, ".", O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  DIR* d = fd >= 0 ? ::fdopendir(fd) : nullptr;
  if (!d) {
    const int err = errno;
    if (fd >= 0) ::close(fd);
    throw InputError(
        fmt::format("{}: cannot list the run directory: {}", shown.string(), std::strerror(err)));
  }
  std::vector<std::string> names;
  while (const dirent* e = ::readdir(d)) {
    const std::string_view n = e->d_name;
    if (n != "." && n != "..") names.emplace_back(n);
  }
  ::closedir(d);
  return names;
}

// Opens the folder `dir` itself (never a link to one) for a run to work in.
int open_folder(const fs::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (fd >= 0) return fd;
  const int err = errno;
  struct stat st {};
  if (::lstat(dir.c_str(), &st) == 0 && S_ISLNK(st.st_mode))
    throw InputError(fmt::format(
        "{}: is a symbolic link; a run directory is never used through a link (name the folder "
        "it points to)",
        dir.string()));
  throw InputError(fmt::format("{}: cannot open: {}", dir.string(), std::strerror(err)));
}

[[noreturn]] void refuse_special(int dir_fd, const std::string& name, const fs::path& p) {
  struct stat st {};
  const bool link =
      ::fstatat(dir_fd, name.c_str(), &st, AT_SYMLINK_NOFOLLOW) == 0 && S_ISLNK(st.st_mode);
  throw InputError(fmt::format(
      "{}: is {}; a run directory's files are never written or read through links or special "
      "files; remove it (nothing was changed)",
      p.string(), link ? "a symbolic link" : "not a regular file"));
}

// Appending to a file with a second name (a hard link) would change that file too.
[[noreturn]] void refuse_shared(const fs::path& p) {
  throw InputError(fmt::format(
      "{}: has more than one name (a hard link); a run directory's files are never written "
      "through links; remove it (nothing was changed)",
      p.string()));
}

constexpr std::string_view kLogFile = "evolve.log";

}  // namespace

bool is_run_directory(const fs::path& dir) {
  struct stat st {};
  return ::lstat((dir / kRunMarker).c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

long long checkpoint_generation(std::string_view name) {
  constexpr std::string_view head = "checkpoint_", tail = ".yaml";
  if (name.size() < head.size() + 6 + tail.size() || name.size() > head.size() + 18 + tail.size())
    return -1;
  if (name.substr(0, head.size()) != head || name.substr(name.size() - tail.size()) != tail)
    return -1;
  const std::string_view digits = name.substr(head.size(), name.size() - head.size() - tail.size());
  if (!std::all_of(digits.begin(), digits.end(),
                   [](char c) { return std::isdigit(static_cast<unsigned char>(c)); }))
    return -1;
  long long g = 0;
  std::from_chars(digits.data(), digits.data() + digits.size(), g);
  return g;
}

bool is_run_file(std::string_view name) {
  return name == "experiment.yaml" || name == "generations.csv" || name == "champion.yaml" ||
         name == "best.yaml" || name == "evolve.log" || name == "evolve.jsonl" ||
         name == "provenance.yaml" || name == "champions.yaml" || name == "hall_of_fame.yaml" ||
         checkpoint_generation(name) >= 0;
}

RunDirectory::RunDirectory(int dir_fd, int fd, fs::path dir)
    : dir_fd_(dir_fd), fd_(fd), dir_(std::move(dir)), suffix_(random_suffix()) {}

RunDirectory::RunDirectory(RunDirectory&& other) noexcept
    : dir_fd_(other.dir_fd_),
      fd_(other.fd_),
      dir_(std::move(other.dir_)),
      created_(std::move(other.created_)),
      old_suffixes_(std::move(other.old_suffixes_)),
      suffix_(std::move(other.suffix_)),
      suffix_saved_(other.suffix_saved_),
      made_dirs_(std::move(other.made_dirs_)) {
  other.dir_fd_ = other.fd_ = -1;
}

RunDirectory::~RunDirectory() {
  if (fd_ >= 0) ::close(fd_);  // closing releases the lock
  if (dir_fd_ >= 0) ::close(dir_fd_);
}

RunDirectory RunDirectory::lock(int dir_fd, int fd, const fs::path& dir) {
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    ::close(fd);
    ::close(dir_fd);
    if (err == EWOULDBLOCK)
      throw InputError(fmt::format(
          "{}: the run directory is in use by another animat process (one at a time); wait for "
          "it to end",
          dir.string()));
    throw InputError(
        fmt::format("{}: cannot lock {}: {}", dir.string(), kRunMarker, std::strerror(err)));
  }
  return RunDirectory(dir_fd, fd, dir);
}

RunDirectory RunDirectory::acquire(const fs::path& dir) {
  if (!is_run_directory(dir))
    throw InputError(fmt::format("{}: not a run directory of animat evolve (no {} in it)",
                                 dir.string(), kRunMarker));
  // The folder is held open and the marker locked inside it: every later step is relative to
  // the folder, whatever is renamed or linked in its place meanwhile.
  const int dir_fd = open_folder(dir);
  const fs::path marker = dir / kRunMarker;
  const int fd = ::openat(dir_fd, std::string(kRunMarker).c_str(),
                          O_RDWR | O_CLOEXEC | O_NOFOLLOW | O_NONBLOCK);
  if (fd < 0) {
    const int err = errno;
    ::close(dir_fd);
    throw InputError(fmt::format("{}: cannot open: {}", marker.string(), std::strerror(err)));
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode) || st.st_nlink > 1) {
    ::close(fd);
    ::close(dir_fd);
    refuse_shared(marker);  // the marker is rewritten in place: a second name would change too
  }
  RunDirectory run = lock(dir_fd, fd, dir);
  run.load_marker();
  // A link or special file under a run file's name is refused before anything changes.
  for (const std::string& name : names_in(dir_fd, dir)) {
    const std::string_view target = atomic_temp_target(name);
    if ((is_run_file(name) || (!target.empty() && is_run_file(target))) &&
        kind_at(dir_fd, name) < 0)
      refuse_special(dir_fd, name, dir / name);
    // A file of the user's under a run file's name would be overwritten when the run gets there.
    if (is_run_file(name) && !run.created_.count(name))
      throw InputError(fmt::format(
          "{}: not written by this run ({} does not list it); move it out of the run directory "
          "(nothing was changed)",
          (dir / name).string(), kRunMarker));
  }
  struct stat log {};
  if (::fstatat(dir_fd, std::string(kLogFile).c_str(), &log, AT_SYMLINK_NOFOLLOW) == 0 &&
      log.st_nlink > 1)
    refuse_shared(dir / kLogFile);
  return run;
}

RunDirectory RunDirectory::create(const fs::path& dir) {
  std::vector<fs::path> made;
  const auto undo = [&] {
    for (auto it = made.rbegin(); it != made.rend(); ++it) ::rmdir(it->c_str());
  };
  // "runs/x/" and "runs/x/." name runs/x: its parent is runs.
  fs::path folder = dir.lexically_normal();
  if (!folder.has_filename()) folder = folder.parent_path();
  std::vector<fs::path> parents;
  std::error_code ec;
  for (fs::path p = folder.parent_path(); !p.empty() && !fs::exists(fs::symlink_status(p, ec));
       p = p.parent_path()) {
    parents.push_back(p);
    if (p == p.parent_path()) break;
  }
  for (auto it = parents.rbegin(); it != parents.rend(); ++it) {
    if (::mkdir(it->c_str(), 0777) != 0 && errno != EEXIST) {
      const int err = errno;
      undo();
      throw InputError(fmt::format("{}: cannot create: {}", it->string(), std::strerror(err)));
    }
    made.push_back(*it);
  }
  if (::mkdir(dir.c_str(), 0777) != 0) {
    const int err = errno;
    undo();
    if (err == EEXIST)
      throw InputError(
          fmt::format("{}: exists (created meanwhile by another process?)", dir.string()));
    throw InputError(fmt::format("{}: cannot create: {}", dir.string(), std::strerror(err)));
  }
  made.push_back(dir);
  const fs::path marker = dir / kRunMarker;
  int dir_fd = -1;
  try {
    dir_fd = open_folder(dir);
    // Still the empty folder just made (not one put in its place meanwhile).
    if (!names_in(dir_fd, dir).empty())
      throw InputError(
          fmt::format("{}: exists (created meanwhile by another process?)", dir.string()));
  } catch (const InputError&) {
    if (dir_fd >= 0) ::close(dir_fd);
    made.pop_back();
    undo();
    throw;
  }
  const int fd = ::openat(dir_fd, std::string(kRunMarker).c_str(),
                          O_RDWR | O_CREAT | O_EXCL | O_CLOEXEC | O_NOFOLLOW, 0644);
  if (fd < 0) {
    const int err = errno;
    ::close(dir_fd);
    undo();
    throw InputError(fmt::format("{}: cannot create: {}", marker.string(), std::strerror(err)));
  }
  try {
    RunDirectory run = lock(::dup(dir_fd), fd, dir);
    run.made_dirs_ = made;
    run.save_marker();
    ::close(dir_fd);
    return run;
  } catch (const InputError&) {
    ::unlinkat(dir_fd, std::string(kRunMarker).c_str(), 0);
    ::close(dir_fd);
    undo();
    throw;
  }
}

void RunDirectory::load_marker() {
  std::string text(1 << 16, '\0');
  const ssize_t n = ::pread(fd_, text.data(), text.size(), 0);
  text.resize(n > 0 ? static_cast<std::size_t>(n) : 0);
  std::istringstream in(text);
  std::string line;
  bool recorded = false;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string key, word;
    words >> key;
    if (key == kCreatedKey) {
      recorded = true;
      while (words >> word)
        if (is_run_file(word)) created_.insert(word);
    } else if (key == kTemporaryKey) {
      while (words >> word)
        if (word.size() == 6 && std::all_of(word.begin(), word.end(), [](char c) {
              return std::isalnum(static_cast<unsigned char>(c));
            }))
          old_suffixes_.push_back(word);
    }
  }
  // A marker of a run begun before runs recorded their files: its run files by name are its
  // own, and the names of its temporary files are unknown (they stay).
  if (!recorded)
    for (const std::string& name : names_in(dir_fd_, dir_))
      if (is_run_file(name) && kind_at(dir_fd_, name) == 1) created_.insert(name);
}

void RunDirectory::save_marker() {
  std::vector<std::string_view> temporary(old_suffixes_.begin(), old_suffixes_.end());
  temporary.push_back(suffix_);
  const std::string text =
      fmt::format("{}{} {}\n{} {}\n", kMarkerHead, kCreatedKey, fmt::join(created_, " "),
                  kTemporaryKey, fmt::join(temporary, " "));
  const fs::path marker = dir_ / kRunMarker;
  const ssize_t w = ::pwrite(fd_, text.data(), text.size(), 0);
  if (w != static_cast<ssize_t>(text.size()) ||
      ::ftruncate(fd_, static_cast<off_t>(text.size())) != 0 || ::fdatasync(fd_) != 0)
    throw InputError(fmt::format("{}: cannot write: {}", marker.string(),
                                 std::strerror(w < 0 ? errno : ENOSPC)));
  suffix_saved_ = true;
}

std::string RunDirectory::temp_name(std::string_view name, std::string_view suffix) {
  return fmt::format(".{}.tmp.{}", name, suffix);
}

void RunDirectory::write(std::string_view name, std::string_view content) {
  const std::string file(name);
  if (kind_at(dir_fd_, file) < 0) refuse_special(dir_fd_, file, dir_ / name);
  // Recorded before it exists: a crash in between leaves a record of nothing, never a file
  // without one; this process's temporary files are named in the marker before it makes any.
  if (created_.emplace(name).second || !suffix_saved_) save_marker();
  replace_file_at(dir_fd_, file, temp_name(name, suffix_), content, dir_ / name);
}

std::string RunDirectory::read(std::string_view name, std::size_t max_bytes) const {
  const std::string file(name);
  const int kind = kind_at(dir_fd_, file);
  if (kind == 0) throw InputError(fmt::format("{}: no such file", (dir_ / name).string()));
  if (kind < 0) refuse_special(dir_fd_, file, dir_ / name);
  return read_file_at(dir_fd_, file, dir_ / name, max_bytes);
}

int RunDirectory::open_append(std::string_view name) {
  const std::string file(name);
  const fs::path p = dir_ / name;
  if (kind_at(dir_fd_, file) < 0) refuse_special(dir_fd_, file, p);
  if (created_.emplace(name).second || !suffix_saved_) save_marker();
  // O_NONBLOCK: a FIFO put there meanwhile fails at once instead of waiting for a reader.
  const int fd =
      ::openat(dir_fd_, file.c_str(),
               O_WRONLY | O_APPEND | O_CREAT | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC, 0644);
  if (fd < 0) {
    if (errno == ELOOP || errno == ENXIO) refuse_special(dir_fd_, file, p);
    throw InputError(fmt::format("{}: cannot open: {}", p.string(), std::strerror(errno)));
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    refuse_special(dir_fd_, file, p);
  }
  if (st.st_nlink > 1) {
    ::close(fd);
    refuse_shared(p);
  }
  ::fcntl(fd, F_SETFL, O_APPEND);
  return fd;
}

void RunDirectory::remove(std::string_view name) {
  const auto it = created_.find(name);
  if (it == created_.end()) return;
  const std::string file(name);
  if (kind_at(dir_fd_, file) == 1 && ::unlinkat(dir_fd_, file.c_str(), 0) != 0 && errno != ENOENT)
    throw InputError(
        fmt::format("{}: cannot remove: {}", (dir_ / name).string(), std::strerror(errno)));
  created_.erase(it);
  save_marker();
}

std::vector<fs::path> RunDirectory::checkpoints(bool own) const {
  std::vector<std::pair<long long, fs::path>> found;
  for (const std::string& name : names_in(dir_fd_, dir_)) {
    const long long g = checkpoint_generation(name);
    if (g >= 0 && kind_at(dir_fd_, name) == 1 && (!own || created_.count(name)))
      found.emplace_back(g, dir_ / name);
  }
  std::sort(found.begin(), found.end());
  std::vector<fs::path> out;
  for (auto& [g, p] : found) out.push_back(std::move(p));
  return out;
}

int RunDirectory::remove_run_files(bool all_files, std::string_view keep) {
  std::vector<std::string> doomed;
  for (const std::string& name : names_in(dir_fd_, dir_)) {
    const std::string_view target = atomic_temp_target(name);
    bool ours = all_files && created_.count(name) > 0 && name != keep;
    if (!target.empty() && is_run_file(target)) {
      const std::string_view suffix = std::string_view(name).substr(name.size() - 6);
      ours = ours ||
             std::find(old_suffixes_.begin(), old_suffixes_.end(), suffix) != old_suffixes_.end();
    }
    if (ours && kind_at(dir_fd_, name) == 1) doomed.push_back(name);
  }
  for (const std::string& name : doomed)
    if (::unlinkat(dir_fd_, name.c_str(), 0) != 0 && errno != ENOENT)
      throw InputError(
          fmt::format("{}: cannot remove: {}", (dir_ / name).string(), std::strerror(errno)));
  old_suffixes_.clear();
  if (all_files) {
    const bool kept = !keep.empty() && created_.count(keep);
    created_.clear();
    if (kept) created_.emplace(keep);
  }
  save_marker();
  return static_cast<int>(doomed.size());
}

void RunDirectory::abandon() noexcept {
  if (made_dirs_.empty()) return;  // not made by this process
  try {
    for (const std::string& name : created_)
      if (kind_at(dir_fd_, name) == 1) ::unlinkat(dir_fd_, name.c_str(), 0);
    for (const std::string& name : created_)
      ::unlinkat(dir_fd_, temp_name(name, suffix_).c_str(), 0);
  } catch (...) {
  }
  ::unlinkat(dir_fd_, std::string(kRunMarker).c_str(), 0);
  // The folders are removed by name only while the name is still the folder the run made.
  struct stat held {
  }, named{};
  if (::fstat(dir_fd_, &held) != 0 || ::lstat(dir_.c_str(), &named) != 0 ||
      held.st_dev != named.st_dev || held.st_ino != named.st_ino)
    return;
  for (auto it = made_dirs_.rbegin(); it != made_dirs_.rend(); ++it) ::rmdir(it->c_str());
}

}  // namespace animat
