// What makes a folder a run directory of `animat evolve`: its marker file, .animat-run, written
// when the directory is created. Nothing but a run directory is ever replaced (--force), and in
// one only the files evolve writes. The marker is also the run's lock: a process working in the
// run holds an advisory lock (flock) on it, released on any exit, so a run directory admits one
// process at a time.
#pragma once

#include <filesystem>
#include <string_view>

namespace animat {

inline constexpr std::string_view kRunMarker = ".animat-run";

// dir/.animat-run is a regular file (not a link).
bool is_run_directory(const std::filesystem::path& dir);

class RunLock {
 public:
  // Locks the run directory `dir`; InputError when it is not one, or another process holds it.
  static RunLock acquire(const std::filesystem::path& dir);
  // Creates `dir` (and its parents) with its marker, locked; InputError when `dir` exists.
  static RunLock create(const std::filesystem::path& dir);

  RunLock(RunLock&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }
  RunLock& operator=(RunLock&&) = delete;
  ~RunLock();

 private:
  explicit RunLock(int fd) : fd_(fd) {}
  // Locks the open marker file `fd` of `dir` and records this process in it.
  static RunLock lock(int fd, const std::filesystem::path& dir);
  int fd_;
};

// A file animat evolve writes in a run directory: experiment.yaml, generations.csv,
// champion.yaml, evolve.log, checkpoint_NNNNNN.yaml.
bool is_run_file(std::string_view name);

// Removes, in a run directory this process has locked, the run files and their temporary
// files (all_files), or only the temporary files a killed process left (!all_files). Nothing
// else is touched. Returns how many were removed; InputError when one cannot be.
int remove_run_files(const std::filesystem::path& dir, bool all_files);

}  // namespace animat
