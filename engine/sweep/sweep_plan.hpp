#pragma once
// The points of a sweep (calibration.md, "ecc_engine sweep"): the full factorial of the
// --vary lists, or with --zip their element-wise pairs. Each point is one ordinary run
// directory, named NNN-key=value-key2=value2 so that a listing reads as the table does.
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace ecc::sweep {

// One --vary KEY=V1,V2,...: the values stay text, checked by the case's schema later.
struct Variable {
    std::string key;
    std::vector<std::string> values;
};

// One run of the sweep: its directory name and its key=value assignments.
struct Point {
    std::string name;
    std::vector<std::pair<std::string, std::string>> values; // in --vary order

    // The assignments as --set takes them ("key=value").
    std::vector<std::string> assignments() const;
};

// Parses one --vary option; throws InputError naming it (no '=', no key, an empty value).
Variable parse_variable(std::string_view option);

// The points, numbered from 000 in order: the factorial varies the last key fastest.
// Throws InputError for no variable, a key given twice, or --zip lists of unequal lengths.
std::vector<Point> make_points(const std::vector<Variable>& variables, bool zip);

} // namespace ecc::sweep
