#include "app/output_directory.hpp"

#include <array>
#include <string_view>

#include <fmt/format.h>

#include "core/error.hpp"
#include "io/checkpoint.hpp"

namespace ecc {

namespace {

// What a run writes into its directory (docs/user-guide.md, "Outputs").
constexpr std::array<std::string_view, 12> run_entries = {
    "config.toml",   "summary.json", checkpoint_file_name, "snapshots",
    "snapshots.pvd", "monitors.csv", "monitors.png",       "final.png",
    "moments.png",   "fibres.csv",   "profile.csv",        "analysis"};

} // namespace

bool holds_run(const std::filesystem::path& dir) {
    std::error_code ec;
    for (const std::string_view marker :
         {std::string_view("config.toml"), std::string_view("summary.json"), checkpoint_file_name,
          std::string_view("snapshots")}) {
        if (std::filesystem::exists(dir / marker, ec)) {
            return true;
        }
    }
    return false;
}

void check_output_directory(const std::filesystem::path& dir, bool overwrite) {
    if (!overwrite && holds_run(dir)) {
        throw InputError(
            fmt::format("--out {}: the directory holds a run; continue it with "
                        "--restart {}, or give a fresh --out (--overwrite replaces it)",
                        dir.string(), dir.string()));
    }
}

void clear_run_files(const std::filesystem::path& dir) {
    for (const std::string_view entry : run_entries) {
        std::error_code ec;
        std::filesystem::remove_all(dir / entry, ec);
        if (ec) {
            throw OutputError(fmt::format("--overwrite: cannot remove '{}': {}",
                                          (dir / entry).string(), ec.message()));
        }
    }
}

} // namespace ecc
