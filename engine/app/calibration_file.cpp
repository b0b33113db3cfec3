#include "app/calibration_file.hpp"

#include <algorithm>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "config/toml_file.hpp"
#include "core/error.hpp"

namespace ecc {

namespace {

std::string where(const std::filesystem::path& file, const toml::node& node) {
    return fmt::format("{}:{}", file.string(), node.source().begin.line);
}

// The keys a table may hold; anything else is refused (a misspelt key would be ignored).
void only_keys(const std::filesystem::path& file, const toml::table& table,
               std::initializer_list<std::string_view> keys, std::string_view name) {
    for (const auto& [key, node] : table) {
        if (std::find(keys.begin(), keys.end(), key.str()) == keys.end()) {
            throw InputError(fmt::format("{}: [{}] has no key '{}' (it takes: {})",
                                         where(file, node), name, key.str(),
                                         fmt::join(keys, ", ")));
        }
    }
}

double number(const std::filesystem::path& file, const toml::table& table, std::string_view key,
              std::string_view name) {
    const toml::node* node = table.get(key);
    if (node == nullptr) {
        throw InputError(fmt::format("{}: [{}] needs '{}'", where(file, table), name, key));
    }
    if (const auto value = node->value<double>()) { // integers too
        return *value;
    }
    throw InputError(fmt::format("{}: [{}] {}: expected a number", where(file, *node), name, key));
}

std::string text(const std::filesystem::path& file, const toml::table& table, std::string_view key,
                 std::string_view name) {
    const toml::node* node = table.get(key);
    if (node == nullptr) {
        throw InputError(fmt::format("{}: [{}] needs '{}'", where(file, table), name, key));
    }
    if (const auto value = node->value<std::string>()) {
        return *value;
    }
    throw InputError(fmt::format("{}: [{}] {}: expected a string", where(file, *node), name, key));
}

// `set = { key = value, ... }` as --set assignments (strings unquoted, as --set takes them).
std::vector<std::string> assignments(const std::filesystem::path& file, const toml::table& table,
                                     std::string_view name) {
    std::vector<std::string> out;
    const toml::node* node = table.get("set");
    if (node == nullptr) {
        return out;
    }
    const toml::table* set = node->as_table();
    if (set == nullptr) {
        throw InputError(fmt::format("{}: [{}] set: expected a table {{ key = value, ... }}",
                                     where(file, *node), name));
    }
    for (const auto& [key, value] : *set) {
        std::string text;
        if (const auto s = value.value_exact<std::string>()) {
            text = *s;
        } else if (const auto b = value.value_exact<bool>()) {
            text = *b ? "true" : "false";
        } else if (const auto i = value.value_exact<std::int64_t>()) {
            text = fmt::format("{}", *i);
        } else if (const auto d = value.value_exact<double>()) {
            text = fmt::format("{}", *d);
        } else {
            throw InputError(fmt::format("{}: [{}] set.{}: expected a number, string or boolean",
                                         where(file, value), name, key.str()));
        }
        out.push_back(fmt::format("{}={}", key.str(), text));
    }
    return out;
}

const toml::array* tables(const std::filesystem::path& file, const toml::table& root,
                          std::string_view name) {
    const toml::node* node = root.get(name);
    if (node == nullptr) {
        return nullptr;
    }
    const toml::array* array = node->as_array();
    if (array == nullptr || !array->is_array_of_tables()) {
        throw InputError(
            fmt::format("{}: {}: expected tables [[{}]]", where(file, *node), name, name));
    }
    return array;
}

} // namespace

CalibrationPlan read_calibration_file(const std::filesystem::path& file) {
    const toml::table root = parse_toml_file(file);
    only_keys(file, root, {"parameter", "measurement", "resolution", "fit"}, "the file");
    CalibrationPlan plan;
    if (const toml::array* parameters = tables(file, root, "parameter")) {
        for (const toml::node& node : *parameters) {
            const toml::table& t = *node.as_table();
            only_keys(file, t, {"key", "lower", "upper", "start"}, "parameter");
            CalibrationParameter p{
                text(file, t, "key", "parameter"), number(file, t, "lower", "parameter"),
                number(file, t, "upper", "parameter"), std::nullopt, where(file, t)};
            if (!(p.lower < p.upper)) {
                throw InputError(fmt::format("{}: [parameter] {}: the bounds are inverted (lower "
                                             "{} is not below upper {})",
                                             p.where, p.key, p.lower, p.upper));
            }
            if (t.contains("start")) {
                p.start = number(file, t, "start", "parameter");
                if (*p.start < p.lower || *p.start > p.upper) {
                    throw InputError(fmt::format("{}: [parameter] {}: start {} is outside the "
                                                 "bounds [{}, {}]",
                                                 p.where, p.key, *p.start, p.lower, p.upper));
                }
            }
            for (const CalibrationParameter& other : plan.parameters) {
                if (other.key == p.key) {
                    throw InputError(
                        fmt::format("{}: [parameter] {}: given twice", p.where, p.key));
                }
            }
            plan.parameters.push_back(p);
        }
    }
    if (const toml::array* measurements = tables(file, root, "measurement")) {
        for (const toml::node& node : *measurements) {
            const toml::table& t = *node.as_table();
            only_keys(file, t, {"case", "index", "value", "uncertainty", "set"}, "measurement");
            CalibrationMeasurement m{text(file, t, "case", "measurement"),
                                     text(file, t, "index", "measurement"),
                                     number(file, t, "value", "measurement"),
                                     number(file, t, "uncertainty", "measurement"),
                                     assignments(file, t, "measurement"),
                                     where(file, t)};
            if (!(m.uncertainty > 0)) {
                throw InputError(fmt::format("{}: [measurement] uncertainty: {} must be above 0",
                                             m.where, m.uncertainty));
            }
            plan.measurements.push_back(m);
        }
    }
    if (plan.parameters.empty() || plan.measurements.empty()) {
        throw InputError(fmt::format("{}: needs at least one [[parameter]] and one "
                                     "[[measurement]]",
                                     file.string()));
    }
    if (plan.measurements.size() < plan.parameters.size()) {
        throw InputError(fmt::format("{}: {} parameters need at least as many measurements, not "
                                     "{}",
                                     file.string(), plan.parameters.size(),
                                     plan.measurements.size()));
    }
    if (const toml::array* levels = tables(file, root, "resolution")) {
        for (const toml::node& node : *levels) {
            only_keys(file, *node.as_table(), {"set"}, "resolution");
            plan.levels.push_back(assignments(file, *node.as_table(), "resolution"));
        }
    }
    if (plan.levels.empty()) {
        plan.levels.emplace_back();
    }
    if (const toml::node* fit = root.get("fit")) {
        const toml::table* t = fit->as_table();
        if (t == nullptr) {
            throw InputError(fmt::format("{}: fit: expected a table [fit]", where(file, *fit)));
        }
        only_keys(file, *t, {"tolerance", "max_evaluations"}, "fit");
        if (t->contains("tolerance")) {
            plan.tolerance = number(file, *t, "tolerance", "fit");
            if (!(plan.tolerance > 0)) {
                throw InputError(
                    fmt::format("{}: [fit] tolerance: must be above 0", where(file, *t)));
            }
        }
        if (t->contains("max_evaluations")) {
            const double n = number(file, *t, "max_evaluations", "fit");
            if (!(n >= 1 && n <= 1000 && n == static_cast<int>(n))) {
                throw InputError(fmt::format(
                    "{}: [fit] max_evaluations: a whole number in [1, 1000]", where(file, *t)));
            }
            plan.max_evaluations = static_cast<int>(n);
        }
    }
    return plan;
}

} // namespace ecc
