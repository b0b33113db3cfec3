// CsvTable: header, bit-exact round trip, row width.
#include <bit>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "io/csv_table.hpp"
#include "io_test_support.hpp"

namespace ecc {
namespace {

std::vector<std::string> split(const std::string& line) {
    std::vector<std::string> fields;
    std::stringstream in(line);
    for (std::string field; std::getline(in, field, ',');) {
        fields.push_back(field);
    }
    return fields;
}

TEST(CsvTable, RoundTripIsBitExact) {
    const std::vector<std::vector<double>> rows{
        {0.0, 0.1, 1.0 / 3.0},
        {5e-324, -1.7976931348623157e308, 2.2250738585072014e-308},
        {-0.0, 123456789.125, 1e21},
    };
    CsvTable table({"time_s", "spread_m", "energy_J"});
    for (const auto& row : rows) {
        table.add_row(row);
    }
    EXPECT_EQ(table.rows(), 3u);

    const test::TempDir dir;
    table.write(dir / "history.csv");
    std::stringstream in(test::read_text(dir / "history.csv"));
    std::string line;
    ASSERT_TRUE(std::getline(in, line));
    EXPECT_EQ(line, "time_s,spread_m,energy_J");
    for (const auto& row : rows) {
        ASSERT_TRUE(std::getline(in, line));
        const std::vector<std::string> fields = split(line);
        ASSERT_EQ(fields.size(), row.size()) << line;
        for (std::size_t c = 0; c < row.size(); ++c) {
            const double parsed = std::strtod(fields[c].c_str(), nullptr);
            EXPECT_EQ(test::bits(parsed), test::bits(row[c])) << fields[c];
        }
    }
    EXPECT_FALSE(std::getline(in, line));
}

TEST(CsvTable, PrintsTheShortestText) {
    CsvTable table({"time_s", "value"});
    table.add_row({0.1, 100.0});
    EXPECT_EQ(table.to_string(), "time_s,value\n0.1,100\n");
}

TEST(CsvTable, RejectsARowOfTheWrongWidth) {
    CsvTable table({"time_s", "spread_m"});
    EXPECT_THROW(table.add_row({1.0}), std::invalid_argument);
    EXPECT_THROW(table.add_row({1.0, 2.0, 3.0}), std::invalid_argument);
    EXPECT_EQ(table.rows(), 0u);
}

TEST(CsvTable, RejectsBadColumnNames) {
    EXPECT_THROW(CsvTable({}), std::invalid_argument);
    EXPECT_THROW(CsvTable({"time_s", ""}), std::invalid_argument);
    EXPECT_THROW(CsvTable({"a,b"}), std::invalid_argument);
    EXPECT_THROW(CsvTable({"a\nb"}), std::invalid_argument);
}

} // namespace
} // namespace ecc
