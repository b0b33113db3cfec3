// Bad input through the real executable (issue 7): 50 mutated case files given to
// `ecc_engine --config FILE --print-config` each end with exit 0, or with exit 2 and one
// line on stderr; no crash, no other status. (tests/config/test_config_fuzz.cpp runs
// 10,000 in process.)
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(ConfigFuzzCommandLine, FiftyMutatedFilesExitZeroOrTwoWithOneLine) {
    const fs::path dir = fs::temp_directory_path() / ("ecc_fuzz_cli_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const fs::path valid = dir / "valid.toml", mutated = dir / "mutated.toml";
    const fs::path out = dir / "out.txt", err = dir / "err.txt";
    ASSERT_EQ(std::system((std::string(ECC_ENGINE_EXE) + " --case dambreak-2d --print-config >" +
                           valid.string())
                              .c_str()),
              0);
    const std::string text = slurp(valid);
    ASSERT_FALSE(text.empty());
    std::mt19937_64 random(7);
    auto pick = [&](std::size_t n) {
        return std::uniform_int_distribution<std::size_t>(0, n - 1)(random);
    };
    static const std::vector<std::string> inserts = {"\nno_such_key = 1\n",
                                                     " = ",
                                                     "'",
                                                     "\"",
                                                     "[",
                                                     "]\n",
                                                     "\n[material]\n",
                                                     "nan",
                                                     "-1e999",
                                                     "\ndx = 'x'\n",
                                                     "\ndx = -1.0\n",
                                                     "\nt_end = true\n",
                                                     "\n\"a\\nb\" = 2\n",
                                                     "\x01\xff",
                                                     "\ncase = 3\n"};
    int zero = 0, two = 0;
    for (int k = 0; k < 50; ++k) {
        std::string m = text;
        if (k % 5 == 4) { // truncated
            m.resize(pick(m.size()));
        } else {
            m.insert(pick(m.size() + 1), inserts[pick(inserts.size())]);
        }
        std::ofstream(mutated, std::ios::binary | std::ios::trunc) << m;
        const std::string command = std::string(ECC_ENGINE_EXE) + " --config " + mutated.string() +
                                    " --print-config >" + out.string() + " 2>" + err.string();
        const int raw = std::system(command.c_str());
        ASSERT_TRUE(WIFEXITED(raw)) << "killed by a signal on:\n" << m;
        const int status = WEXITSTATUS(raw);
        const std::string message = slurp(err);
        if (status == 0) {
            ++zero;
            EXPECT_TRUE(message.empty()) << message;
        } else {
            ++two;
            ASSERT_EQ(status, 2) << message << "\n--- input:\n" << m;
            EXPECT_EQ(std::count(message.begin(), message.end(), '\n'), 1) << message;
        }
    }
    fs::remove_all(dir);
    EXPECT_GT(two, 10);
}

} // namespace
