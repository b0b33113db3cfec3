#pragma once
// Every output file is written atomically: to a temporary name in the same directory,
// flushed to disk (fsync), then renamed over the target. A reader never sees a half
// file, and a failed write leaves the previous version intact.
#include <filesystem>
#include <string_view>

namespace ecc {

// Throws OutputError naming the path when the file cannot be written.
void write_file_atomically(const std::filesystem::path& path, std::string_view contents);

// Creates the directory (and its parents); throws OutputError naming it on failure.
void create_output_directory(const std::filesystem::path& dir);

} // namespace ecc
