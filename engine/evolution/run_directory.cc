#include "engine/evolution/run_directory.h"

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

// What is at `p` (links not followed): 0 nothing, 1 a regular file, -1 anything else.
int kind_at(const fs::path& p) {
  struct stat st {};
  if (::lstat(p.c_str(), &st) != 0) return 0;
  return S_ISREG(st.st_mode) ? 1 : -1;
}

[[noreturn]] void refuse_special(const fs::path& p) {
  struct stat st {};
  const bool link = ::lstat(p.c_str(), &st) == 0 && S_ISLNK(st.st_mode);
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
  return kind_at(dir / kRunMarker) == 1;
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
         name == "evolve.log" || name == "evolve.jsonl" || name == "provenance.yaml" ||
         name == "champions.yaml" || name == "hall_of_fame.yaml" ||
         checkpoint_generation(name) >= 0;
}

RunDirectory::RunDirectory(int fd, fs::path dir)
    : fd_(fd), dir_(std::move(dir)), suffix_(random_suffix()) {}

RunDirectory::RunDirectory(RunDirectory&& other) noexcept
    : fd_(other.fd_),
      dir_(std::move(other.dir_)),
      created_(std::move(other.created_)),
      old_suffixes_(std::move(other.old_suffixes_)),
      suffix_(std::move(other.suffix_)),
      suffix_saved_(other.suffix_saved_),
      made_dirs_(std::move(other.made_dirs_)) {
  other.fd_ = -1;
}

RunDirectory::~RunDirectory() {
  if (fd_ >= 0) ::close(fd_);  // closing releases the lock
}

RunDirectory RunDirectory::lock(int fd, const fs::path& dir) {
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
  return RunDirectory(fd, dir);
}

RunDirectory RunDirectory::acquire(const fs::path& dir) {
  if (!is_run_directory(dir))
    throw InputError(fmt::format("{}: not a run directory of animat evolve (no {} in it)",
                                 dir.string(), kRunMarker));
  const fs::path marker = dir / kRunMarker;
  const int fd = ::open(marker.c_str(), O_RDWR | O_CLOEXEC | O_NOFOLLOW | O_NONBLOCK);
  if (fd < 0)
    throw InputError(fmt::format("{}: cannot open: {}", marker.string(), std::strerror(errno)));
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode) || st.st_nlink > 1) {
    ::close(fd);
    refuse_shared(marker);  // the marker is rewritten in place: a second name would change too
  }
  RunDirectory run = lock(fd, dir);
  run.load_marker();
  // A link or special file under a run file's name is refused before anything changes.
  std::error_code ec;
  for (const auto& f : fs::directory_iterator(dir, ec)) {
    const std::string name = f.path().filename().string();
    const std::string_view target = atomic_temp_target(name);
    if ((is_run_file(name) || (!target.empty() && is_run_file(target))) && kind_at(f.path()) < 0)
      refuse_special(f.path());
    // A file of the user's under a run file's name would be overwritten when the run gets there.
    if (is_run_file(name) && !run.created_.count(name))
      throw InputError(fmt::format(
          "{}: not written by this run ({} does not list it); move it out of the run directory "
          "(nothing was changed)",
          f.path().string(), kRunMarker));
  }
  struct stat log {};
  if (::lstat((dir / kLogFile).c_str(), &log) == 0 && log.st_nlink > 1)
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
  const int fd = ::open(marker.c_str(), O_RDWR | O_CREAT | O_EXCL | O_CLOEXEC | O_NOFOLLOW, 0644);
  if (fd < 0) {
    const int err = errno;
    undo();
    throw InputError(fmt::format("{}: cannot create: {}", marker.string(), std::strerror(err)));
  }
  try {
    RunDirectory run = lock(fd, dir);
    run.made_dirs_ = made;
    run.save_marker();
    return run;
  } catch (const InputError&) {
    ::unlink(marker.c_str());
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
  if (!recorded) {
    std::error_code ec;
    for (const auto& f : fs::directory_iterator(dir_, ec)) {
      const std::string name = f.path().filename().string();
      if (is_run_file(name) && kind_at(f.path()) == 1) created_.insert(name);
    }
  }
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

fs::path RunDirectory::temp_path(std::string_view name, std::string_view suffix) const {
  return dir_ / fmt::format(".{}.tmp.{}", name, suffix);
}

void RunDirectory::write(std::string_view name, std::string_view content) {
  const fs::path target = dir_ / name;
  if (kind_at(target) < 0) refuse_special(target);
  // Recorded before it exists: a crash in between leaves a record of nothing, never a file
  // without one.
  // this process's temporary files are named in the marker before it makes any.
  if (created_.emplace(name).second || !suffix_saved_) save_marker();
  replace_file_through(target, temp_path(name, suffix_), content);
}

std::string RunDirectory::read(std::string_view name, std::size_t max_bytes) const {
  const fs::path p = dir_ / name;
  const int kind = kind_at(p);
  if (kind == 0) throw InputError(fmt::format("{}: no such file", p.string()));
  if (kind < 0) refuse_special(p);
  return read_file(p, max_bytes);
}

int RunDirectory::open_append(std::string_view name) {
  const fs::path p = dir_ / name;
  if (kind_at(p) < 0) refuse_special(p);
  if (created_.emplace(name).second || !suffix_saved_) save_marker();
  // O_NONBLOCK: a FIFO put there meanwhile fails at once instead of waiting for a reader.
  const int fd =
      ::open(p.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC, 0644);
  if (fd < 0) {
    if (errno == ELOOP || errno == ENXIO) refuse_special(p);
    throw InputError(fmt::format("{}: cannot open: {}", p.string(), std::strerror(errno)));
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    refuse_special(p);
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
  const fs::path p = dir_ / name;
  if (kind_at(p) == 1 && ::unlink(p.c_str()) != 0 && errno != ENOENT)
    throw InputError(fmt::format("{}: cannot remove: {}", p.string(), std::strerror(errno)));
  created_.erase(it);
  save_marker();
}

std::vector<fs::path> RunDirectory::checkpoints(bool own) const {
  std::vector<std::pair<long long, fs::path>> found;
  std::error_code ec;
  for (const auto& f : fs::directory_iterator(dir_, ec)) {
    const std::string name = f.path().filename().string();
    const long long g = checkpoint_generation(name);
    if (g >= 0 && kind_at(f.path()) == 1 && (!own || created_.count(name)))
      found.emplace_back(g, f.path());
  }
  std::sort(found.begin(), found.end());
  std::vector<fs::path> out;
  for (auto& [g, p] : found) out.push_back(std::move(p));
  return out;
}

int RunDirectory::remove_run_files(bool all_files, std::string_view keep) {
  std::vector<fs::path> doomed;
  std::error_code ec;
  for (const auto& f : fs::directory_iterator(dir_, ec)) {
    const std::string name = f.path().filename().string();
    const std::string_view target = atomic_temp_target(name);
    bool ours = all_files && created_.count(name) > 0 && name != keep;
    if (!target.empty() && is_run_file(target)) {
      const std::string_view suffix = std::string_view(name).substr(name.size() - 6);
      ours = ours ||
             std::find(old_suffixes_.begin(), old_suffixes_.end(), suffix) != old_suffixes_.end();
    }
    if (ours && kind_at(f.path()) == 1) doomed.push_back(f.path());
  }
  if (ec)
    throw InputError(
        fmt::format("{}: cannot list the run directory: {}", dir_.string(), ec.message()));
  for (const fs::path& p : doomed)
    if (::unlink(p.c_str()) != 0 && errno != ENOENT)
      throw InputError(fmt::format("{}: cannot remove: {}", p.string(), std::strerror(errno)));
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
      if (kind_at(dir_ / name) == 1) ::unlink((dir_ / name).c_str());
    for (const std::string& name : created_) ::unlink(temp_path(name, suffix_).c_str());
  } catch (...) {
  }
  ::unlink((dir_ / kRunMarker).c_str());
  for (auto it = made_dirs_.rbegin(); it != made_dirs_.rend(); ++it) ::rmdir(it->c_str());
}

}  // namespace animat
