#pragma once
// A TOML file read whole (toml++), its faults as InputError: "FILE:LINE: malformed TOML:
// ...", or "FILE: cannot read config file: ..." when it cannot be read.
#include <filesystem>

#include <toml++/toml.h>

namespace ecc {

toml::table parse_toml_file(const std::filesystem::path& file);

} // namespace ecc
