#include "io/csv_table.hpp"

#include <stdexcept>

#include <fmt/format.h>

#include "io/atomic_file.hpp"

namespace ecc {

CsvTable::CsvTable(std::vector<std::string> columns) : columns_(std::move(columns)) {
    if (columns_.empty()) {
        throw std::invalid_argument("CsvTable: a table needs at least one column");
    }
    for (const std::string& name : columns_) {
        if (name.empty() || name.find_first_of(",\"\r\n") != std::string::npos) {
            throw std::invalid_argument(
                fmt::format("CsvTable: '{}' is not a valid column name", name));
        }
    }
}

void CsvTable::add_row(std::span<const double> values) {
    if (values.size() != columns_.size()) {
        throw std::invalid_argument(fmt::format("CsvTable: a row of {} values for {} columns",
                                                values.size(), columns_.size()));
    }
    values_.insert(values_.end(), values.begin(), values.end());
}

std::string CsvTable::to_string() const {
    std::string text = fmt::format("{}\n", fmt::join(columns_, ","));
    for (std::size_t row = 0; row < rows(); ++row) {
        const auto first = values_.begin() + static_cast<std::ptrdiff_t>(row * columns_.size());
        // {} prints the shortest text that reads back as the same double.
        fmt::format_to(std::back_inserter(text), "{}\n",
                       fmt::join(first, first + static_cast<std::ptrdiff_t>(columns_.size()), ","));
    }
    return text;
}

void CsvTable::write(const std::filesystem::path& path) const {
    write_file_atomically(path, to_string());
}

} // namespace ecc
