#pragma once
// Running ecc_engine from the case tests: its exit status and stderr, and the monitors and
// summary a run wrote.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace ecc::test {

struct EngineResult {
    int status = -1;
    std::string err;
};

inline EngineResult run_engine(const std::string& arguments, const std::filesystem::path& scratch) {
    const std::filesystem::path err = scratch / "stderr.txt";
    const std::string command = std::string(ECC_ENGINE_EXE) + " " + arguments + " >" +
                                (scratch / "stdout.txt").string() + " 2>" + err.string();
    const int raw = std::system(command.c_str());
    std::ifstream in(err);
    return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1,
            std::string(std::istreambuf_iterator<char>(in), {})};
}

// monitors.csv as columns by name.
inline std::map<std::string, std::vector<double>> read_monitors(const std::filesystem::path& csv) {
    std::ifstream in(csv);
    std::string line;
    std::getline(in, line);
    std::vector<std::string> names;
    std::stringstream header(line);
    for (std::string name; std::getline(header, name, ',');) {
        names.push_back(name);
    }
    std::map<std::string, std::vector<double>> columns;
    while (std::getline(in, line)) {
        std::stringstream row(line);
        std::string cell;
        for (std::size_t k = 0; k < names.size() && std::getline(row, cell, ','); ++k) {
            columns[names[k]].push_back(std::stod(cell));
        }
    }
    return columns;
}

inline nlohmann::json read_json(const std::filesystem::path& file) {
    std::ifstream in(file);
    return nlohmann::json::parse(in);
}

} // namespace ecc::test
