// Atomic writes: failures throw OutputError naming the path and leave the previous file
// intact. Tests run as root, where permission bits stop nothing, so failures are
// provoked by other means: a parent that is a regular file, /proc, a directory in the
// way of the temporary file, and a file size limit.
#include <csignal>
#include <filesystem>
#include <string>

#include <sys/resource.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/csv_table.hpp"
#include "io/particle_snapshot.hpp"
#include "io/pvd_index.hpp"
#include "io/run_summary.hpp"
#include "io/vtu_writer.hpp"
#include "io_test_support.hpp"

namespace ecc {
namespace {

namespace fs = std::filesystem;

// Expects f() to throw OutputError whose message names `path`.
template <class F>
void expect_output_error_naming(const fs::path& path, F&& f) {
    try {
        f();
        ADD_FAILURE() << "no OutputError for " << path;
    } catch (const OutputError& e) {
        EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
    }
}

std::size_t entries_in(const fs::path& dir) {
    return static_cast<std::size_t>(
        std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

TEST(AtomicFile, WritesAndReplacesTheContents) {
    const test::TempDir dir;
    write_file_atomically(dir / "out.txt", "first");
    write_file_atomically(dir / "out.txt", "second");
    EXPECT_EQ(test::read_text(dir / "out.txt"), "second");
    EXPECT_EQ(entries_in(dir.path()), 1u); // no temporary left behind
}

TEST(AtomicFile, ParentThatIsARegularFileThrowsNamingThePath) {
    const test::TempDir dir;
    write_file_atomically(dir / "plain_file", "x");
    const fs::path target = dir / "plain_file" / "out.csv";
    expect_output_error_naming(target, [&] { write_file_atomically(target, "data"); });
}

TEST(AtomicFile, MissingDirectoryThrowsNamingThePath) {
    const test::TempDir dir;
    const fs::path target = dir / "no_such_directory" / "out.csv";
    expect_output_error_naming(target, [&] { write_file_atomically(target, "data"); });
}

TEST(AtomicFile, UnwritableDirectoryThrowsNamingThePath) {
    const fs::path target = "/proc/ecc_engine_test_output.csv";
    expect_output_error_naming(target, [&] { write_file_atomically(target, "data"); });
}

TEST(AtomicFile, CreateOutputDirectoryUnderARegularFileThrowsNamingIt) {
    const test::TempDir dir;
    write_file_atomically(dir / "plain_file", "x");
    const fs::path target = dir / "plain_file" / "run";
    expect_output_error_naming(target, [&] { create_output_directory(target); });
    EXPECT_NO_THROW(create_output_directory(dir / "a" / "b"));
    EXPECT_TRUE(fs::is_directory(dir / "a" / "b"));
}

TEST(AtomicFile, FailedOpenLeavesThePreviousFileIntact) {
    const test::TempDir dir;
    const fs::path target = dir / "summary.json";
    write_file_atomically(target, "previous");
    // A directory where the temporary file would be created makes the open fail.
    fs::create_directory(dir / fmt::format(".summary.json.tmp{}", ::getpid()));
    expect_output_error_naming(target, [&] { write_file_atomically(target, "new"); });
    EXPECT_EQ(test::read_text(target), "previous");
}

// Lowers the file size limit (which binds root too) for its lifetime, with SIGXFSZ
// ignored so that an oversized write fails with EFBIG instead of ending the process.
class FileSizeLimit {
public:
    explicit FileSizeLimit(rlim_t bytes) {
        ::getrlimit(RLIMIT_FSIZE, &saved_);
        previous_handler_ = std::signal(SIGXFSZ, SIG_IGN);
        const rlimit lowered{bytes, saved_.rlim_max};
        ::setrlimit(RLIMIT_FSIZE, &lowered);
    }
    ~FileSizeLimit() {
        ::setrlimit(RLIMIT_FSIZE, &saved_);
        std::signal(SIGXFSZ, previous_handler_);
    }
    FileSizeLimit(const FileSizeLimit&) = delete;
    FileSizeLimit& operator=(const FileSizeLimit&) = delete;

private:
    rlimit saved_{};
    void (*previous_handler_)(int) = nullptr;
};

TEST(AtomicFile, FailedWriteLeavesThePreviousFileAndNoTemporary) {
    const test::TempDir dir;
    const fs::path target = dir / "history.csv";
    write_file_atomically(target, "previous");
    const std::string too_big(1 << 20, 'x');
    {
        const FileSizeLimit limit(64 * 1024);
        expect_output_error_naming(target, [&] { write_file_atomically(target, too_big); });
    }
    EXPECT_EQ(test::read_text(target), "previous");
    EXPECT_EQ(entries_in(dir.path()), 1u);
}

TEST(AtomicFile, EveryWriterThrowsOutputErrorNamingThePath) {
    const test::TempDir dir;
    write_file_atomically(dir / "plain_file", "x");
    const fs::path blocked = dir / "plain_file";

    expect_output_error_naming(blocked / "a.csv",
                               [&] { CsvTable({"time_s"}).write(blocked / "a.csv"); });
    expect_output_error_naming(blocked / "a.pvd", [&] { PvdIndex().write(blocked / "a.pvd"); });
    expect_output_error_naming(blocked / "a.vtu", [&] { VtuSnapshot().write(blocked / "a.vtu"); });
    expect_output_error_naming(blocked / "b.vtu",
                               [&] { write_particle_snapshot(blocked / "b.vtu", Particles(2)); });
    expect_output_error_naming(blocked / "summary.json",
                               [&] { RunSummary().write(blocked / "summary.json"); });
}

} // namespace
} // namespace ecc
