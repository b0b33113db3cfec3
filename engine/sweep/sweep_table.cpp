#include "sweep/sweep_table.hpp"

#include <fstream>
#include <set>

#include <fmt/format.h>

namespace ecc::sweep {

namespace {

std::string csv_cell(const std::string& text) {
    if (text.find_first_of(",\"\n") == std::string::npos) {
        return text;
    }
    std::string out = "\"";
    for (const char c : text) {
        out += c == '"' ? std::string("\"\"") : std::string(1, c);
    }
    return out + "\"";
}

// Appends ",cell" (one append a piece: GCC 12 misreads "," + text as overlapping copies).
void add_cell(std::string& line, const std::string& cell) {
    line += ',';
    line += cell;
}

std::string number_cell(const std::optional<double>& value) {
    return value ? fmt::format("{}", *value) : std::string(); // shortest round trip
}

std::optional<double> json_number(const nlohmann::json& j) {
    return j.is_number() ? std::optional<double>(j.get<double>()) : std::nullopt;
}

} // namespace

std::optional<nlohmann::json> read_summary(const std::filesystem::path& run_dir) {
    std::ifstream in(run_dir / "summary.json");
    if (!in) {
        return std::nullopt;
    }
    const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
    return j.is_object() ? std::optional<nlohmann::json>(j) : std::nullopt;
}

Row read_row(const Point& point, const std::filesystem::path& run_dir,
             std::optional<int> exit_status) {
    Row row{point.name, {}, "not run", {}, std::nullopt};
    for (const auto& [key, value] : point.values) {
        row.values.push_back(value);
    }
    const bool summary_is_this_runs =
        !exit_status || *exit_status == 0 || *exit_status == 3 || *exit_status == 130;
    if (!summary_is_this_runs) {
        row.status = fmt::format("failed (exit {}): see run.log", *exit_status);
        return row;
    }
    const auto summary = read_summary(run_dir);
    if (!summary) {
        return row;
    }
    row.status = summary->value("status", std::string("no status"));
    if (summary->contains("indices") && (*summary)["indices"].is_object()) {
        for (const auto& [name, value] : (*summary)["indices"].items()) {
            row.indices[name] = json_number(value);
        }
    }
    if (summary->contains("wall_time_s")) {
        row.wall_time_s = json_number((*summary)["wall_time_s"]);
    }
    return row;
}

std::string table_csv(const std::vector<std::string>& keys, const std::vector<Row>& rows) {
    std::set<std::string> index_names;
    for (const Row& row : rows) {
        for (const auto& [name, value] : row.indices) {
            index_names.insert(name);
        }
    }
    std::string text = "run";
    for (const std::string& key : keys) {
        add_cell(text, csv_cell(key));
    }
    text += ",status";
    for (const std::string& name : index_names) {
        add_cell(text, csv_cell(name));
    }
    text += ",wall_time_s\n";
    for (const Row& row : rows) {
        text += csv_cell(row.run);
        for (const std::string& value : row.values) {
            add_cell(text, csv_cell(value));
        }
        add_cell(text, csv_cell(row.status));
        for (const std::string& name : index_names) {
            const auto found = row.indices.find(name);
            add_cell(text, found == row.indices.end() ? std::string() : number_cell(found->second));
        }
        add_cell(text, number_cell(row.wall_time_s));
        text += '\n';
    }
    return text;
}

nlohmann::json to_json(const Row& row) {
    nlohmann::json indices = nlohmann::json::object();
    for (const auto& [name, value] : row.indices) {
        indices[name] = value ? nlohmann::json(*value) : nlohmann::json(nullptr);
    }
    return {{"run", row.run},
            {"values", row.values},
            {"status", row.status},
            {"indices", indices},
            {"wall_time_s", row.wall_time_s ? nlohmann::json(*row.wall_time_s) : nlohmann::json()}};
}

Row row_from_json(const nlohmann::json& j) {
    Row row{j.at("run").get<std::string>(),
            j.at("values").get<std::vector<std::string>>(),
            j.at("status").get<std::string>(),
            {},
            json_number(j.at("wall_time_s"))};
    for (const auto& [name, value] : j.at("indices").items()) {
        row.indices[name] = json_number(value);
    }
    return row;
}

} // namespace ecc::sweep
