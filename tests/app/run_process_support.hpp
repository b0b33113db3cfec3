#pragma once
// Running ecc_engine as a child process a test can interrupt (SIGINT once a run has written
// some monitor rows), and comparing what two runs wrote, for the restart tests.
#include <algorithm>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace ecc::test {

inline std::string slurp(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

inline std::size_t line_count(const std::string& text) {
    return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

inline std::size_t lines_in(const std::filesystem::path& p) {
    return line_count(slurp(p));
}

inline nlohmann::json summary_of(const std::filesystem::path& run_dir) {
    return nlohmann::json::parse(slurp(run_dir / "summary.json"));
}

struct Process {
    pid_t pid;
};

// Starts ecc_engine with `arguments`, stderr into `err`; `file_size_limit` (bytes, 0:
// none) is set with setrlimit(RLIMIT_FSIZE), SIGXFSZ ignored, as a full disk.
inline Process start(const std::vector<std::string>& arguments, const std::filesystem::path& err,
                     rlim_t file_size_limit = 0) {
    const pid_t pid = ::fork();
    if (pid == 0) {
        const int fd = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        ::dup2(fd, 2);
        const int null = ::open("/dev/null", O_WRONLY);
        ::dup2(null, 1);
        if (file_size_limit > 0) {
            std::signal(SIGXFSZ, SIG_IGN);
            const rlimit limit{file_size_limit, file_size_limit};
            ::setrlimit(RLIMIT_FSIZE, &limit);
        }
        std::vector<char*> argv{const_cast<char*>(ECC_ENGINE_EXE)};
        for (const auto& a : arguments) {
            argv.push_back(const_cast<char*>(a.c_str()));
        }
        argv.push_back(nullptr);
        ::execv(ECC_ENGINE_EXE, argv.data());
        ::_exit(127);
    }
    return {pid};
}

// The exit status, -1 when the process did not exit normally.
inline int wait_for(const Process& p) {
    int raw = 0;
    ::waitpid(p.pid, &raw, 0);
    return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

inline int run(const std::vector<std::string>& arguments, const std::filesystem::path& err,
               rlim_t file_size_limit = 0) {
    return wait_for(start(arguments, err, file_size_limit));
}

// Starts the run into `out` and sends SIGINT once monitors.csv holds `rows` rows (below
// its header); returns the exit status.
inline int run_interrupted(const std::vector<std::string>& arguments,
                           const std::filesystem::path& out, const std::filesystem::path& err,
                           std::size_t rows) {
    const Process p = start(arguments, err);
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (lines_in(out / "monitors.csv") < rows + 1 &&
           std::chrono::steady_clock::now() < give_up) {
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    ::kill(p.pid, SIGINT);
    return wait_for(p);
}

inline std::string step_file(const std::string& prefix, int step) {
    char name[64];
    std::snprintf(name, sizeof name, "%s%06d.vtu", prefix.c_str(), step);
    return name;
}

// The two run directories end with the same snapshots (at least `min_snapshots`), index,
// monitors and indices, byte for byte.
inline void expect_same_result(const std::filesystem::path& a, const std::filesystem::path& b,
                               std::size_t min_snapshots) {
    std::size_t snapshots = 0;
    for (const auto& entry : std::filesystem::directory_iterator(a / "snapshots")) {
        const std::filesystem::path name = entry.path().filename();
        ++snapshots;
        EXPECT_TRUE(slurp(entry.path()) == slurp(b / "snapshots" / name)) << name << " differs";
    }
    EXPECT_GE(snapshots, min_snapshots);
    EXPECT_EQ(slurp(a / "snapshots.pvd"), slurp(b / "snapshots.pvd"));
    EXPECT_EQ(slurp(a / "monitors.csv"), slurp(b / "monitors.csv"));
    const auto sa = summary_of(a);
    const auto sb = summary_of(b);
    EXPECT_EQ(sb["status"], "ok");
    EXPECT_EQ(sa["steps"], sb["steps"]);
    EXPECT_EQ(sa["simulated_time_s"], sb["simulated_time_s"]); // exact: same doubles
    EXPECT_EQ(sa["indices"], sb["indices"]);
}

} // namespace ecc::test
