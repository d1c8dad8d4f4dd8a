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

// The same steps inside the folder open as `dir_fd`, for folders whose owner holds them open
// and records the temporary files it makes (run directories): the temporary file `temp_name`
// is created exclusively (never through a link) and renamed over `name`, both relative to
// `dir_fd`, so a folder renamed or replaced by a link meanwhile changes nothing elsewhere.
// `shown` is the path errors name.
void replace_file_at(int dir_fd, const std::string& name, const std::string& temp_name,
                     std::string_view content, const std::filesystem::path& shown);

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

// Reads regular file `name` of the folder open as `dir_fd`, never through a link, as read_file
// does (errors name `shown`).
std::string read_file_at(int dir_fd, const std::string& name, const std::filesystem::path& shown,
                         std::size_t max_bytes = std::numeric_limits<std::size_t>::max());

// The name of the file whose temporary file `file_name` is (write_file_atomic names them
// ".NAME.tmp.XXXXXX"), or "" when it is not one.
std::string_view atomic_temp_target(std::string_view file_name);

}  // namespace animat
