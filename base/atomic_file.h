// Output files are replaced atomically: write a temporary file beside the target, fsync it,
// rename it over the target, fsync the folder. A crash leaves the old file or the new one,
// never a partial one. A symbolic link to a regular file replaces the file it points to (the
// link stays); a target that is not a regular file (a device, a FIFO, /dev/stdout) is written
// to directly and never replaced.
#pragma once

#include <cstddef>
#include <filesystem>
#include <initializer_list>
#include <limits>
#include <string>
#include <string_view>

namespace animat {

// Throws InputError naming the path when any step fails; the target is then untouched.
void write_file_atomic(const std::filesystem::path& path, std::string_view content);

// The same steps through a temporary file of the caller's choosing, `temp` in the folder of
// `target`: created exclusively (never through a link), renamed over `target`. For folders whose
// owner records the temporary files it makes (run directories).
void replace_file_through(const std::filesystem::path& target, const std::filesystem::path& temp,
                          std::string_view content);

// Removes the temporary files of the writes under way, for a signal handler that ends the
// process (async-signal-safe: only unlink).
void remove_pending_temp_files() noexcept;

// Creates a folder for output files (and its parents); throws InputError naming it when it
// cannot.
void create_output_dir(const std::filesystem::path& dir);

// Refuses (InputError naming it) an output file write_file_atomic could not write: a folder, a
// link to a missing file, a file in a missing or read-only folder. Commands call it before the
// work that makes the content, so a bad path costs nothing.
void check_output_file(const std::filesystem::path& path);
// The same for an output folder create_output_dir would make or use.
void check_output_dir(const std::filesystem::path& dir);
// The folder and the files `names` a command will write in it.
void check_output_files(const std::filesystem::path& dir, std::initializer_list<std::string> names);

// Reads a whole regular file; throws InputError naming the path when it cannot, or when it
// holds more than max_bytes ("PATH:1:1: file: N bytes is more than the limit of M", checked
// before reading).
std::string read_file(const std::filesystem::path& path,
                      std::size_t max_bytes = std::numeric_limits<std::size_t>::max());

// The name of the file whose temporary file `file_name` is (write_file_atomic names them
// ".NAME.tmp.XXXXXX"), or "" when it is not one.
std::string_view atomic_temp_target(std::string_view file_name);

}  // namespace animat
