// What makes a folder a run directory of `animat evolve`: its marker file, .animat-run, written
// when the directory is created. The marker is also the run's lock: a process working in the
// run holds an advisory lock (flock) on it, released on any exit, so a run directory admits one
// process at a time. And it is the run's record of what it made: the run files it created and
// the names of its temporary files. Nothing else is ever removed (--force, --resume, checkpoint
// rotation), and no run file is written or read through a link or into a special file.
#pragma once

#include <cstddef>
#include <filesystem>
#include <limits>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace animat {

inline constexpr std::string_view kRunMarker = ".animat-run";

// dir/.animat-run is a regular file (not a link).
bool is_run_directory(const std::filesystem::path& dir);

// A file animat evolve writes in a run directory: experiment.yaml, generations.csv,
// champion.yaml, evolve.log, checkpoint_NNNNNN.yaml.
bool is_run_file(std::string_view name);

// The generation of a checkpoint file name (checkpoint_NNNNNN.yaml), or -1 when it is not one.
long long checkpoint_generation(std::string_view name);

// A locked run directory, held open: every file is created, renamed, read and removed relative
// to the folder it locked (openat, renameat, unlinkat), so renaming the folder or putting a
// link in its place, or above it, while it runs changes nothing outside it. Acquiring one
// refuses a link, special file or file of the user's under a run file's name (a run records
// the files it writes in its marker).
class RunDirectory {
 public:
  // Locks the run directory `dir`; InputError when it is not one, or another process holds it.
  static RunDirectory acquire(const std::filesystem::path& dir);
  // Creates `dir` (and its parents) with its marker, locked; InputError when `dir` exists or is
  // a link. What it made is removed again when it fails.
  static RunDirectory create(const std::filesystem::path& dir);

  RunDirectory(RunDirectory&& other) noexcept;
  RunDirectory& operator=(RunDirectory&&) = delete;
  ~RunDirectory();

  const std::filesystem::path& dir() const { return dir_; }

  // Replaces run file `name` atomically; InputError when it is a link or not a regular file.
  void write(std::string_view name, std::string_view content);
  // Reads run file `name`; InputError when it is missing, a link or not a regular file.
  std::string read(std::string_view name,
                   std::size_t max_bytes = std::numeric_limits<std::size_t>::max()) const;
  // Opens run file `name` for appending (its descriptor; the caller closes it); InputError when
  // it is a link or not a regular file.
  int open_append(std::string_view name);
  // Removes run file `name` when this program created it (a regular file); else leaves it.
  void remove(std::string_view name);
  // The checkpoint files present (regular files), oldest generation first; `own`: only those
  // this run wrote.
  std::vector<std::filesystem::path> checkpoints(bool own = false) const;

  // Removes the temporary files of earlier processes (all_files false), or also every run file
  // the run created but `keep` (all_files: --force). Returns how many were removed; InputError
  // when one cannot be.
  int remove_run_files(bool all_files, std::string_view keep = {});
  // Removes everything the run made, the folder too (a new run that failed before it could be
  // resumed). Best effort: what cannot be removed stays.
  void abandon() noexcept;

 private:
  RunDirectory(int dir_fd, int fd, std::filesystem::path dir);
  static RunDirectory lock(int dir_fd, int fd, const std::filesystem::path& dir);
  void load_marker();
  void save_marker();
  static std::string temp_name(std::string_view name, std::string_view suffix);

  int dir_fd_;  // the folder
  int fd_;      // its marker, locked
  std::filesystem::path dir_;
  std::set<std::string, std::less<>> created_;    // run files this program made
  std::vector<std::string> old_suffixes_;         // of the temporary files of earlier processes
  std::string suffix_;                            // of this process's temporary files
  bool suffix_saved_ = false;                     // in the marker
  std::vector<std::filesystem::path> made_dirs_;  // by create(), innermost last
};

}  // namespace animat
