// A second signal while the final plot is drawn (issue 35): the engine exits at once
// (128 + SIGINT) and takes its plotting child with it, so that no monitors.png (nor final.png)
// appears after the exit.
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "app/run_process_support.hpp"

namespace {

namespace fs = std::filesystem;

// The first child of `pid`'s main thread, or 0 (/proc/PID/task/PID/children).
pid_t child_of(pid_t pid) {
    std::ifstream in("/proc/" + std::to_string(pid) + "/task/" + std::to_string(pid) + "/children");
    pid_t child = 0;
    in >> child;
    return child;
}

TEST(PlotChild, DoesNotOutliveTheEngineAfterADoubleSignal) {
    const fs::path dir =
        fs::temp_directory_path() / ("ecc_plot_child_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    const fs::path out = dir / "run";
    const ecc::test::Process engine =
        ecc::test::start({"--case", "hydrostatic-2d", "--set", "dx=0.02", "--set", "t_end=0.01",
                          "--threads", "1", "--out", out.string()},
                         dir / "err.txt");
    pid_t child = 0;
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while ((child = child_of(engine.pid)) == 0 && std::chrono::steady_clock::now() < give_up) {
        std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    ASSERT_NE(child, 0) << "the run drew no plot (it forks only for the plot)";
    ::kill(engine.pid, SIGINT);
    // Apart, so that the two are not merged into one pending signal (the plot takes ~1 s).
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    ::kill(engine.pid, SIGINT);
    EXPECT_EQ(ecc::test::wait_for(engine), 128 + SIGINT);
    // The child was killed and reaped by the engine: it is gone, now and later.
    EXPECT_NE(::kill(child, 0), 0) << "plotting child " << child << " outlived the engine";
    std::this_thread::sleep_for(std::chrono::seconds(2));
    EXPECT_FALSE(fs::exists(out / "monitors.png"));
    EXPECT_FALSE(fs::exists(out / "final.png"));
    fs::remove_all(dir);
}

} // namespace
