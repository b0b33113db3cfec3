// Long runs a user can trust (issue 7), through the real executable: a run interrupted by
// SIGINT exits 130 with status "interrupted" and a checkpoint, and `--restart` completes it
// bit for bit as the uninterrupted run (1 and 2 threads); damaged checkpoints are refused
// with one line and exit 2; an unwritable output directory and a full disk (a file-size
// limit: writes fail with EFBIG) stop the run with exit 4 and leave the previous files
// intact.
#include <chrono>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <zlib.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

std::size_t lines_in(const fs::path& p) {
    const std::string text = slurp(p);
    return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

// A settling column at coarse dx: about a second of wall time, a monitor row every 0.05 s
// of simulated time.
std::vector<std::string> short_run(const fs::path& out, int threads) {
    return {"--case", "hydrostatic-2d", "--set",     "dx=0.02",
            "--set",  "t_end=1.0",      "--set",     "output_interval=0.05",
            "--out",  out.string(),     "--threads", std::to_string(threads)};
}

struct Process {
    pid_t pid;
};

// Starts ecc_engine with `arguments`, stderr into `err`; `file_size_limit` (bytes, 0:
// none) is set with setrlimit(RLIMIT_FSIZE), SIGXFSZ ignored, as a full disk.
Process start(const std::vector<std::string>& arguments, const fs::path& err,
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

int wait_for(const Process& p) {
    int raw = 0;
    ::waitpid(p.pid, &raw, 0);
    return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

int run(const std::vector<std::string>& arguments, const fs::path& err,
        rlim_t file_size_limit = 0) {
    return wait_for(start(arguments, err, file_size_limit));
}

std::size_t line_count(const std::string& text) {
    return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

class LongRunTest : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() /
               ("ecc_long_" + std::to_string(::getpid()) + "_" +
                ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    // Runs to the end uninterrupted into `name`.
    fs::path reference(const std::string& name, int threads) {
        const fs::path out = dir_ / name;
        EXPECT_EQ(run(short_run(out, threads), dir_ / (name + ".err")), 0)
            << slurp(dir_ / (name + ".err"));
        return out;
    }

    // Starts the run into `name` and sends SIGINT once it has written four monitor rows.
    int interrupted(const std::string& name, int threads) {
        const fs::path out = dir_ / name;
        const Process p = start(short_run(out, threads), dir_ / (name + ".err"));
        const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
        while (lines_in(out / "monitors.csv") < 5 && std::chrono::steady_clock::now() < give_up) {
            std::this_thread::sleep_for(std::chrono::milliseconds(2));
        }
        ::kill(p.pid, SIGINT);
        return wait_for(p);
    }

    // The two run directories end with the same snapshots, index, monitors and indices.
    static void expect_same_result(const fs::path& a, const fs::path& b) {
        std::size_t snapshots = 0;
        for (const auto& entry : fs::directory_iterator(a / "snapshots")) {
            const fs::path name = entry.path().filename();
            ++snapshots;
            EXPECT_EQ(slurp(entry.path()), slurp(b / "snapshots" / name)) << name;
        }
        EXPECT_GT(snapshots, 10u);
        EXPECT_EQ(slurp(a / "snapshots.pvd"), slurp(b / "snapshots.pvd"));
        EXPECT_EQ(slurp(a / "monitors.csv"), slurp(b / "monitors.csv"));
        const auto sa = nlohmann::json::parse(slurp(a / "summary.json"));
        const auto sb = nlohmann::json::parse(slurp(b / "summary.json"));
        EXPECT_EQ(sb["status"], "ok");
        EXPECT_EQ(sa["steps"], sb["steps"]);
        EXPECT_EQ(sa["simulated_time_s"], sb["simulated_time_s"]); // exact: same doubles
        EXPECT_EQ(sa["indices"], sb["indices"]);
    }

    void interrupt_and_restart(int threads) {
        const fs::path a = reference("a", threads);
        const fs::path b = dir_ / "b";
        ASSERT_EQ(interrupted("b", threads), 130) << slurp(dir_ / "b.err");
        const auto summary = nlohmann::json::parse(slurp(b / "summary.json"));
        EXPECT_EQ(summary["status"], "interrupted");
        const auto steps_a = nlohmann::json::parse(slurp(a / "summary.json"))["steps"];
        ASSERT_LT(summary["steps"], steps_a) << "the run ended before the signal";
        EXPECT_TRUE(fs::exists(b / "checkpoint.bin"));
        EXPECT_TRUE(fs::exists(b / "snapshots" /
                               fmt_step("interrupted_step_", summary["steps"].get<int>())));
        ASSERT_EQ(run({"--restart", b.string(), "--threads", std::to_string(threads)},
                      dir_ / "restart.err"),
                  0)
            << slurp(dir_ / "restart.err");
        fs::remove(b / "snapshots" / fmt_step("interrupted_step_", summary["steps"].get<int>()));
        expect_same_result(a, b);
    }

    static std::string fmt_step(const std::string& prefix, int step) {
        char name[64];
        std::snprintf(name, sizeof name, "%s%06d.vtu", prefix.c_str(), step);
        return name;
    }

    // `--restart dir` fails with exit 2 and one line holding `fragment`.
    void expect_refused(const fs::path& run_dir, const std::string& fragment) {
        const fs::path err = dir_ / "refused.err";
        EXPECT_EQ(run({"--restart", run_dir.string()}, err), 2) << slurp(err);
        const std::string text = slurp(err);
        EXPECT_EQ(line_count(text), 1u) << text;
        EXPECT_NE(text.find(fragment), std::string::npos) << text;
    }

    fs::path dir_;
};

TEST_F(LongRunTest, InterruptedRunRestartsBitForBitOneThread) {
    interrupt_and_restart(1);
}

TEST_F(LongRunTest, InterruptedRunRestartsBitForBitTwoThreads) {
    interrupt_and_restart(2);
}

TEST_F(LongRunTest, DamagedCheckpointsAreRefused) {
    const fs::path a = reference("a", 1);
    const std::string good = slurp(a / "checkpoint.bin");
    auto write = [&](const std::string& bytes) { std::ofstream(a / "checkpoint.bin") << bytes; };

    std::string flipped = good;
    flipped[flipped.size() / 2] ^= 0x10;
    write(flipped);
    expect_refused(a, "corrupted: checksum mismatch");

    write(good.substr(0, good.size() - 100));
    expect_refused(a, "truncated");

    // A checkpoint of another format or engine version, with a valid checksum.
    auto resealed = [](std::string bytes) {
        const std::size_t body = bytes.size() - 4;
        const auto crc = static_cast<std::uint32_t>(
            ::crc32(::crc32(0L, Z_NULL, 0), reinterpret_cast<const Bytef*>(bytes.data()),
                    static_cast<uInt>(body)));
        std::memcpy(bytes.data() + body, &crc, 4);
        return bytes;
    };
    std::string other_format = good;
    other_format[8] = 99; // the format version follows the 8 magic bytes
    write(resealed(other_format));
    expect_refused(a, "checkpoint format 99");

    std::string other_engine = good;
    other_engine[16] = '9'; // the engine version's first character, after its length
    write(resealed(other_engine));
    expect_refused(a, "written by ecc_engine 9");

    std::string header_damage = good;
    header_damage[16] = '9';
    write(header_damage);
    expect_refused(a, "corrupted: checksum mismatch"); // the checksum covers the header too

    write("not a checkpoint at all");
    expect_refused(a, "not an ecc_engine checkpoint");

    write(good); // intact again, but the run's configuration was edited
    {
        std::string config = slurp(a / "config.toml");
        const auto at = config.find("t_end = 1.0");
        ASSERT_NE(at, std::string::npos) << config;
        config.replace(at, 11, "t_end = 1.5");
        std::ofstream(a / "config.toml") << config;
    }
    expect_refused(a, "written for another configuration");

    fs::remove(a / "checkpoint.bin");
    expect_refused(a, "no checkpoint.bin");
}

TEST_F(LongRunTest, UnwritableOutputDirectoryIsNamed) {
    std::ofstream(dir_ / "plain_file") << "x";
    const fs::path out = dir_ / "plain_file" / "run";
    const fs::path err = dir_ / "err";
    EXPECT_EQ(run(short_run(out, 1), err), 4);
    const std::string text = slurp(err);
    EXPECT_EQ(line_count(text), 1u) << text;
    EXPECT_NE(text.find(out.string()), std::string::npos) << text;
}

// A full disk: the file-size limit lets the snapshots (~10 kB here) through and fails the
// checkpoint (~20 kB). The interrupted run's checkpoint and the index stay as they were,
// no temporary is left behind, and the restart without the limit still completes the run.
TEST_F(LongRunTest, FullDiskLeavesThePreviousFilesIntact) {
    const fs::path b = dir_ / "b";
    ASSERT_EQ(interrupted("b", 1), 130) << slurp(dir_ / "b.err");
    const std::string checkpoint = slurp(b / "checkpoint.bin");
    const std::string index = slurp(b / "snapshots.pvd");
    const rlim_t limit = static_cast<rlim_t>(checkpoint.size() * 3 / 4);
    ASSERT_GT(limit, fs::file_size(b / "snapshots" / "step_000000.vtu"));
    const fs::path err = dir_ / "full.err";
    EXPECT_EQ(run({"--restart", b.string(), "--threads", "1"}, err, limit), 4) << slurp(err);
    const std::string text = slurp(err);
    EXPECT_EQ(line_count(text.substr(text.find("ecc_engine: error"))), 1u) << text;
    EXPECT_NE(text.find((b / "checkpoint.bin").string()), std::string::npos) << text;
    EXPECT_EQ(slurp(b / "checkpoint.bin"), checkpoint);
    EXPECT_GE(slurp(b / "snapshots.pvd").size(), index.size()); // complete, maybe longer
    for (const auto& entry : fs::directory_iterator(b)) {
        EXPECT_EQ(entry.path().filename().string().find(".checkpoint.bin.tmp"), std::string::npos);
    }
    EXPECT_EQ(run({"--restart", b.string(), "--threads", "1"}, dir_ / "again.err"), 0)
        << slurp(dir_ / "again.err");
}

} // namespace
