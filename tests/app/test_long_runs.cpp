// Long runs a user can trust (issue 7), through the real executable: a run interrupted by
// SIGINT exits 130 with status "interrupted" and a checkpoint, and `--restart` completes it
// bit for bit as the uninterrupted run (1 and 2 threads), also from the checkpoint alone in
// another directory (its snapshots.pvd then lists only the snapshots there); damaged
// checkpoints are refused with one line and exit 2; an unwritable output directory and a
// full disk (a file-size limit: writes fail with EFBIG) stop the run with exit 4 and leave
// the previous files intact.
#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <zlib.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "app/run_process_support.hpp"

namespace {

namespace fs = std::filesystem;
using namespace ecc::test;

// A settling column at coarse dx: about a second of wall time, a monitor row every 0.05 s
// of simulated time.
std::vector<std::string> short_run(const fs::path& out, int threads) {
    return {"--case", "hydrostatic-2d", "--set",     "dx=0.02",
            "--set",  "t_end=1.0",      "--set",     "output_interval=0.05",
            "--out",  out.string(),     "--threads", std::to_string(threads)};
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
        return run_interrupted(short_run(out, threads), out, dir_ / (name + ".err"), 4);
    }

    void interrupt_and_restart(int threads) {
        const fs::path a = reference("a", threads);
        const fs::path b = dir_ / "b";
        ASSERT_EQ(interrupted("b", threads), 130) << slurp(dir_ / "b.err");
        const auto summary = summary_of(b);
        EXPECT_EQ(summary["status"], "interrupted");
        const auto steps_a = summary_of(a)["steps"];
        ASSERT_LT(summary["steps"], steps_a) << "the run ended before the signal";
        EXPECT_TRUE(fs::exists(b / "checkpoint.bin"));
        EXPECT_TRUE(fs::exists(b / "snapshots" /
                               step_file("interrupted_step_", summary["steps"].get<int>())));
        ASSERT_EQ(run({"--restart", b.string(), "--threads", std::to_string(threads)},
                      dir_ / "restart.err"),
                  0)
            << slurp(dir_ / "restart.err");
        fs::remove(b / "snapshots" / step_file("interrupted_step_", summary["steps"].get<int>()));
        expect_same_result(a, b, 11);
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

// The checkpoint restarted on its own (copied with its config.toml into an empty
// directory, as scripts/validation-relay.sh carries a run to another machine): the run
// ends as the uninterrupted one, and snapshots.pvd indexes only the snapshots that exist,
// those written after the restart, each the uninterrupted run's byte for byte.
TEST_F(LongRunTest, CheckpointRestartedAloneIndexesOnlyTheSnapshotsThere) {
    const fs::path a = reference("a", 1);
    const fs::path b = dir_ / "b", c = dir_ / "c";
    ASSERT_EQ(interrupted("b", 1), 130) << slurp(dir_ / "b.err");
    fs::create_directories(c);
    fs::copy_file(b / "checkpoint.bin", c / "checkpoint.bin");
    fs::copy_file(b / "config.toml", c / "config.toml");
    const fs::path err = dir_ / "alone.err";
    ASSERT_EQ(run({"--restart", c.string(), "--threads", "1"}, err), 0) << slurp(err);
    EXPECT_NE(slurp(err).find("earlier snapshots are not there"), std::string::npos) << slurp(err);

    // The files snapshots.pvd names, in order.
    const auto indexed = [](const fs::path& run_dir) {
        const std::string index = slurp(run_dir / "snapshots.pvd");
        std::vector<std::string> files;
        for (std::size_t at = index.find("file=\""); at != std::string::npos;
             at = index.find("file=\"", at + 1)) {
            const std::size_t begin = at + 6;
            files.push_back(index.substr(begin, index.find('"', begin) - begin));
        }
        return files;
    };
    const std::vector<std::string> all = indexed(a), there = indexed(c);
    ASSERT_FALSE(there.empty());
    ASSERT_LT(there.size(), all.size()); // the earlier ones left out
    EXPECT_TRUE(std::equal(there.rbegin(), there.rend(), all.rbegin())); // the last ones
    for (const std::string& file : there) {
        EXPECT_TRUE(fs::exists(c / file)) << file << " is indexed but missing";
        EXPECT_TRUE(slurp(c / file) == slurp(a / file)) << file << " differs";
    }
    std::size_t files = 0;
    for (const auto& entry : fs::directory_iterator(c / "snapshots")) {
        files += entry.path().filename().string().starts_with("step_") ? 1 : 0;
    }
    EXPECT_EQ(there.size(), files);
    EXPECT_EQ(slurp(c / "monitors.csv"), slurp(a / "monitors.csv"));
    EXPECT_EQ(summary_of(c)["indices"], summary_of(a)["indices"]);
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
