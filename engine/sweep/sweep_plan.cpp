#include "sweep/sweep_plan.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "core/error.hpp"

namespace ecc::sweep {

namespace {

// A value as it may stand in a directory name: anything but [A-Za-z0-9._+-] becomes '_'.
std::string name_safe(std::string_view text) {
    std::string out(text);
    for (char& c : out) {
        const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
                          (c >= '0' && c <= '9') || c == '.' || c == '_' || c == '+' || c == '-';
        if (!keep) {
            c = '_';
        }
    }
    return out;
}

std::string point_name(std::size_t index, std::size_t count,
                       const std::vector<std::pair<std::string, std::string>>& values) {
    const int width = std::max<int>(3, static_cast<int>(fmt::format("{}", count - 1).size()));
    std::string name = fmt::format("{:0{}}", index, width);
    for (const auto& [key, value] : values) {
        name += fmt::format("-{}={}", key, name_safe(value));
    }
    return name;
}

} // namespace

std::vector<std::string> Point::assignments() const {
    std::vector<std::string> out;
    for (const auto& [key, value] : values) {
        out.push_back(key + "=" + value);
    }
    return out;
}

Variable parse_variable(std::string_view option) {
    const std::size_t equals = option.find('=');
    if (equals == std::string_view::npos || equals == 0) {
        throw InputError(fmt::format("--vary {}: expected KEY=V1,V2,...", option));
    }
    Variable variable{std::string(option.substr(0, equals)), {}};
    std::string_view rest = option.substr(equals + 1);
    while (true) {
        const std::size_t comma = rest.find(',');
        const std::string_view value = rest.substr(0, comma);
        if (value.empty()) {
            throw InputError(fmt::format("--vary {}: an empty value in the list", option));
        }
        variable.values.emplace_back(value);
        if (comma == std::string_view::npos) {
            break;
        }
        rest = rest.substr(comma + 1);
    }
    return variable;
}

std::vector<Point> make_points(const std::vector<Variable>& variables, bool zip) {
    if (variables.empty()) {
        throw InputError("--vary: give at least one KEY=V1,V2,...");
    }
    for (std::size_t i = 0; i < variables.size(); ++i) {
        for (std::size_t j = 0; j < i; ++j) {
            if (variables[i].key == variables[j].key) {
                throw InputError(
                    fmt::format("--vary {}: the key is varied twice", variables[i].key));
            }
        }
        if (zip && variables[i].values.size() != variables[0].values.size()) {
            throw InputError(fmt::format("--zip: --vary {} has {} values, --vary {} has {}",
                                         variables[i].key, variables[i].values.size(),
                                         variables[0].key, variables[0].values.size()));
        }
    }
    std::size_t count = zip ? variables[0].values.size() : 1;
    if (!zip) {
        for (const Variable& v : variables) {
            count *= v.values.size();
        }
    }
    std::vector<Point> points(count);
    for (std::size_t p = 0; p < count; ++p) {
        std::size_t rest = p; // the factorial's mixed-radix digits, the last key fastest
        std::vector<std::pair<std::string, std::string>> values(variables.size());
        for (std::size_t k = variables.size(); k-- > 0;) {
            const std::size_t n = variables[k].values.size();
            const std::size_t digit = zip ? p : rest % n;
            rest = zip ? rest : rest / n;
            values[k] = {variables[k].key, variables[k].values[digit]};
        }
        points[p] = Point{point_name(p, count, values), std::move(values)};
    }
    return points;
}

} // namespace ecc::sweep
