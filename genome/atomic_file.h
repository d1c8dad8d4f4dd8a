// Output files are replaced atomically: write a temporary file beside the target, fsync it,
// rename it over the target, fsync the folder. A crash leaves the old file or the new one,
// never a partial one.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace animat {

// Throws InputError naming the path when any step fails; the target is then untouched.
void write_file_atomic(const std::filesystem::path& path, std::string_view content);

// Creates a folder for output files (and its parents); throws InputError naming it when it
// cannot.
void create_output_dir(const std::filesystem::path& dir);

// Reads a whole regular file; throws InputError naming the path when it cannot.
std::string read_file(const std::filesystem::path& path);

}  // namespace animat
