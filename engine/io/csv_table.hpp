#pragma once
// CsvTable: a table of doubles with a fixed header, built in memory and written
// atomically. Column names carry their units (e.g. "time_s", "spread_m"). Numbers are
// printed as the shortest text that reads back as the same double, so two runs'
// files compare bit for bit exactly when their values do.
#include <filesystem>
#include <initializer_list>
#include <span>
#include <string>
#include <vector>

namespace ecc {

class CsvTable {
public:
    // Throws std::invalid_argument if there is no column, or a name is empty or holds
    // a comma, quote or line break.
    explicit CsvTable(std::vector<std::string> columns);

    // Throws std::invalid_argument unless the row has one value per column.
    void add_row(std::span<const double> values);
    void add_row(std::initializer_list<double> values) {
        add_row(std::span<const double>(values.begin(), values.size()));
    }

    const std::vector<std::string>& columns() const { return columns_; }
    std::size_t rows() const { return values_.size() / columns_.size(); }
    // Every value, row after row.
    std::span<const double> values() const { return values_; }

    std::string to_string() const;
    // Atomic; throws OutputError naming the path.
    void write(const std::filesystem::path& path) const;

private:
    std::vector<std::string> columns_;
    std::vector<double> values_; // row after row
};

} // namespace ecc
