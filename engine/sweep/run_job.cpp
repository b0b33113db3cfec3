#include "sweep/run_job.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "io/checkpoint.hpp"
#include "sweep/sweep_table.hpp"

namespace ecc::sweep {

namespace fs = std::filesystem;

Job job_for(const RunSpec& spec) {
    Job job;
    job.log = spec.dir / "run.log";
    if (fs::exists(spec.dir / checkpoint_file_name) && fs::exists(spec.dir / "config.toml")) {
        job.arguments = {"--restart", spec.dir.string()};
    } else {
        job.arguments = {"--case", spec.case_name};
        if (spec.config_file) {
            job.arguments.insert(job.arguments.end(),
                                 {"--config", fs::absolute(*spec.config_file).string()});
        }
        for (const std::string& assignment : spec.assignments) {
            job.arguments.insert(job.arguments.end(), {"--set", assignment});
        }
        job.arguments.insert(job.arguments.end(), {"--out", spec.dir.string()});
        // A run's files (app/output_directory.cpp, holds_run), here without a checkpoint.
        if (fs::exists(spec.dir / "config.toml") || fs::exists(spec.dir / "summary.json") ||
            fs::exists(spec.dir / "snapshots")) {
            job.arguments.push_back("--overwrite");
        }
    }
    job.arguments.insert(job.arguments.end(), {"--threads", std::to_string(spec.threads)});
    return job;
}

void create_run_directory(const fs::path& dir) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) {
        throw OutputError(fmt::format("--out: cannot create '{}': {}", dir.string(), ec.message()));
    }
}

bool run_has_ended(const fs::path& dir) {
    const auto summary = read_summary(dir);
    if (!summary || !summary->contains("status") || !(*summary)["status"].is_string()) {
        return false;
    }
    const std::string status = (*summary)["status"];
    return status == "ok" || status.starts_with("stopped");
}

} // namespace ecc::sweep
