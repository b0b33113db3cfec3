#include "config/config.hpp"
#include "config/toml_file.hpp"

#include <algorithm>
#include <charconv>
#include <stdexcept>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <toml++/toml.h>

#include "core/error.hpp"

namespace ecc {

namespace {

std::string_view type_name(ValueType t) {
    switch (t) {
    case ValueType::real:
        return "a number";
    case ValueType::integer:
        return "an integer";
    case ValueType::boolean:
        return "true or false";
    case ValueType::choice:
    case ValueType::text:
        return "a string";
    }
    return "?";
}

std::string_view node_type_name(const toml::node& n) {
    switch (n.type()) {
    case toml::node_type::table:
        return "a table";
    case toml::node_type::array:
        return "an array";
    case toml::node_type::string:
        return "a string";
    case toml::node_type::integer:
        return "an integer";
    case toml::node_type::floating_point:
        return "a floating-point number";
    case toml::node_type::boolean:
        return "a boolean";
    default:
        return "a date or time";
    }
}

std::string join(const std::vector<std::string>& items) {
    std::string out;
    for (const auto& s : items) {
        out += (out.empty() ? "" : ", ") + s;
    }
    return out;
}

// Checks range and choices; returns an error text, or empty when the value is fine.
std::string check_value(const ParameterSpec& spec, const Value& v) {
    if (spec.type == ValueType::real || spec.type == ValueType::integer) {
        const double x = spec.type == ValueType::real
                             ? std::get<double>(v)
                             : static_cast<double>(std::get<std::int64_t>(v));
        if (!std::isfinite(x)) {
            return fmt::format("key '{}': {} is not a finite number", spec.key, x);
        }
        if ((spec.min && x < *spec.min) || (spec.max && x > *spec.max)) {
            return fmt::format("key '{}': {}{} is out of range [{}, {}]", spec.key, x,
                               spec.unit.empty() ? "" : " " + spec.unit,
                               spec.min ? fmt::format("{}", *spec.min) : "-inf",
                               spec.max ? fmt::format("{}", *spec.max) : "inf");
        }
    }
    if (spec.type == ValueType::choice) {
        const auto& s = std::get<std::string>(v);
        if (std::find(spec.choices.begin(), spec.choices.end(), s) == spec.choices.end()) {
            return fmt::format("key '{}': '{}' is not one of: {}", spec.key, s, join(spec.choices));
        }
    }
    return {};
}

// Reads a TOML node as the spec's type; nullopt when the node has another type.
std::optional<Value> value_from_node(const ParameterSpec& spec, const toml::node& n) {
    switch (spec.type) {
    case ValueType::real:
        if (auto f = n.as_floating_point()) {
            return Value{f->get()};
        }
        if (auto i = n.as_integer()) {
            return Value{static_cast<double>(i->get())};
        }
        return std::nullopt;
    case ValueType::integer:
        if (auto i = n.as_integer()) {
            return Value{i->get()};
        }
        return std::nullopt;
    case ValueType::boolean:
        if (auto b = n.as_boolean()) {
            return Value{b->get()};
        }
        return std::nullopt;
    case ValueType::choice:
    case ValueType::text:
        if (auto s = n.as_string()) {
            return Value{s->get()};
        }
        return std::nullopt;
    }
    return std::nullopt;
}

// Reads command-line text as the spec's type; nullopt when it is not of that type.
std::optional<Value> value_from_text(const ParameterSpec& spec, std::string_view text) {
    switch (spec.type) {
    case ValueType::real: {
        double x = 0;
        auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), x);
        if (ec != std::errc{} || end != text.data() + text.size() || text.empty()) {
            return std::nullopt;
        }
        return Value{x};
    }
    case ValueType::integer: {
        std::int64_t x = 0;
        auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), x);
        if (ec != std::errc{} || end != text.data() + text.size() || text.empty()) {
            return std::nullopt;
        }
        return Value{x};
    }
    case ValueType::boolean:
        if (text == "true") {
            return Value{true};
        }
        if (text == "false") {
            return Value{false};
        }
        return std::nullopt;
    case ValueType::choice:
    case ValueType::text:
        return Value{std::string(text)};
    }
    return std::nullopt;
}

// A key or name from the input as it can appear in a one-line message: control characters
// (a quoted TOML key may hold a line break) escaped.
std::string printable(std::string_view text) {
    std::string out;
    for (const char c : text) {
        const auto u = static_cast<unsigned char>(c);
        if (c == '\n') {
            out += "\\n";
        } else if (u < 0x20 || u == 0x7f) {
            out += fmt::format("\\x{:02x}", u);
        } else {
            out += c;
        }
    }
    return out;
}

std::string format_value(const Value& v) {
    return std::visit(
        [](const auto& x) -> std::string {
            using T = std::decay_t<decltype(x)>;
            if constexpr (std::is_same_v<T, double>) {
                std::string s = fmt::format("{}", x);
                if (s.find_first_of(".eEn") == std::string::npos) { // keep it a TOML float
                    s += ".0";
                }
                return s;
            } else if constexpr (std::is_same_v<T, bool>) {
                return x ? "true" : "false";
            } else if constexpr (std::is_same_v<T, std::string>) {
                toml::value<std::string> node(x);
                std::ostringstream out;
                out << node;
                return out.str();
            } else {
                return fmt::format("{}", x);
            }
        },
        v);
}

} // namespace

toml::table parse_toml_file(const std::filesystem::path& file) {
    try {
        return toml::parse_file(file.string());
    } catch (const toml::parse_error& e) {
        const auto line = e.source().begin.line;
        if (line == 0) { // toml++ reports unreadable files without a position
            throw InputError(
                fmt::format("{}: cannot read config file: {}", file.string(), e.description()));
        }
        throw InputError(fmt::format("{}:{}: malformed TOML: {}", file.string(), line,
                                     printable(e.description())));
    }
}

Config::Config(std::string case_name, ParameterSchema schema)
    : case_name_(std::move(case_name)), schema_(std::move(schema)) {
    for (const auto& spec : schema_.specs()) {
        values_.emplace(spec.key, spec.default_value);
    }
}

void Config::set(const ParameterSpec& spec, Value v, const std::string& where) {
    if (auto problem = check_value(spec, v); !problem.empty()) {
        throw InputError(fmt::format("{}: {}", where, printable(problem)));
    }
    values_[spec.key] = std::move(v);
}

void Config::apply_file(const std::filesystem::path& file) {
    const toml::table root = parse_toml_file(file);
    const auto where = [&](const toml::node& n) {
        return fmt::format("{}:{}", file.string(), n.source().begin.line);
    };
    const auto is_table_prefix = [this](const std::string& path) {
        const std::string prefix = path + ".";
        return std::any_of(schema_.specs().begin(), schema_.specs().end(),
                           [&](const ParameterSpec& s) { return s.key.starts_with(prefix); });
    };

    auto walk = [&](auto&& self, const toml::table& table, const std::string& prefix) -> void {
        for (const auto& [k, node] : table) {
            const std::string path =
                prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
            if (path == "case") {
                const auto* name = node.as_string();
                if (name == nullptr) {
                    throw InputError(fmt::format("{}: key 'case': expected a string, got {}",
                                                 where(node), node_type_name(node)));
                }
                if (name->get() != case_name_) {
                    throw InputError(fmt::format("{}: key 'case': the file is for case '{}', "
                                                 "not '{}'",
                                                 where(node), printable(name->get()), case_name_));
                }
                continue;
            }
            const ParameterSpec* spec = schema_.find(path);
            if (spec == nullptr) {
                if (const auto* sub = node.as_table(); sub != nullptr && is_table_prefix(path)) {
                    self(self, *sub, path);
                    continue;
                }
                throw InputError(fmt::format("{}: unknown key '{}' for case '{}'", where(node),
                                             printable(path), case_name_));
            }
            auto v = value_from_node(*spec, node);
            if (!v) {
                throw InputError(fmt::format("{}: key '{}': expected {}, got {}", where(node), path,
                                             type_name(spec->type), node_type_name(node)));
            }
            set(*spec, std::move(*v), where(node));
        }
    };
    walk(walk, root, "");
}

void Config::apply_assignment(std::string_view assignment) {
    const std::string where = fmt::format("--set {}", assignment);
    const auto eq = assignment.find('=');
    if (eq == std::string_view::npos || eq == 0) {
        throw InputError(fmt::format("{}: expected key=value", where));
    }
    const std::string key(assignment.substr(0, eq));
    const std::string_view text = assignment.substr(eq + 1);
    const ParameterSpec* spec = schema_.find(key);
    if (spec == nullptr) {
        throw InputError(
            fmt::format("{}: unknown key '{}' for case '{}'", where, printable(key), case_name_));
    }
    auto v = value_from_text(*spec, text);
    if (!v) {
        throw InputError(fmt::format("{}: key '{}': expected {}, got '{}'", where, key,
                                     type_name(spec->type), text));
    }
    set(*spec, std::move(*v), where);
}

const Value& Config::value(std::string_view key, ValueType expected) const {
    const ParameterSpec* spec = schema_.find(key);
    const bool text_like = expected == ValueType::text || expected == ValueType::choice;
    const bool type_ok =
        spec != nullptr &&
        (spec->type == expected ||
         (text_like && (spec->type == ValueType::text || spec->type == ValueType::choice)));
    if (!type_ok) {
        // A programming error in a case, not a user's: the case asked for a key it
        // never declared, or with the wrong type.
        throw std::logic_error(fmt::format("case '{}' reads undeclared key '{}' as {}", case_name_,
                                           key, type_name(expected)));
    }
    return values_.find(key)->second;
}

double Config::real(std::string_view key) const {
    return std::get<double>(value(key, ValueType::real));
}
std::int64_t Config::integer(std::string_view key) const {
    return std::get<std::int64_t>(value(key, ValueType::integer));
}
bool Config::boolean(std::string_view key) const {
    return std::get<bool>(value(key, ValueType::boolean));
}
const std::string& Config::text(std::string_view key) const {
    return std::get<std::string>(value(key, ValueType::text));
}

namespace {

// What a key admits, for the comment of --print-config: "; range [min, max]" (or one bound),
// "; one of a, b, c", "; true or false".
std::string allowed_values(const ParameterSpec& spec) {
    if (!spec.choices.empty()) {
        return fmt::format("; one of {}", fmt::join(spec.choices, ", "));
    }
    if (spec.type == ValueType::boolean) {
        return "; true or false";
    }
    if (spec.min && spec.max) {
        return fmt::format("; range [{}, {}]", *spec.min, *spec.max);
    }
    if (spec.min) {
        return fmt::format("; range >= {}", *spec.min);
    }
    if (spec.max) {
        return fmt::format("; range <= {}", *spec.max);
    }
    return "";
}

} // namespace

std::string Config::to_toml() const {
    // Top-level keys first, then one [table] per dotted prefix, in schema order.
    std::map<std::string, std::vector<const ParameterSpec*>> by_table;
    std::vector<std::string> table_order;
    for (const auto& spec : schema_.specs()) {
        const auto dot = spec.key.rfind('.');
        const std::string table = dot == std::string::npos ? "" : spec.key.substr(0, dot);
        if (!by_table.contains(table)) {
            table_order.push_back(table);
        }
        by_table[table].push_back(&spec);
    }
    std::stable_partition(table_order.begin(), table_order.end(),
                          [](const std::string& t) { return t.empty(); });

    std::string out = fmt::format("# ecc_engine {} resolved configuration: rerun with\n"
                                  "#   ecc_engine --config <this file>\n"
                                  "case = {}\n",
                                  ECC_VERSION, format_value(Value{case_name_}));
    for (const auto& table : table_order) {
        if (!table.empty()) {
            out += fmt::format("\n[{}]\n", table);
        }
        for (const ParameterSpec* spec : by_table[table]) {
            const std::string name = table.empty() ? spec->key : spec->key.substr(table.size() + 1);
            const std::string unit = spec->unit.empty() ? "" : " [" + spec->unit + "]";
            out += fmt::format("{} = {}  # {}{}{}\n", name,
                               format_value(values_.find(spec->key)->second), spec->description,
                               unit, allowed_values(*spec));
        }
    }
    return out;
}

std::optional<std::string> Config::case_name_in_file(const std::filesystem::path& file) {
    const toml::table root = parse_toml_file(file);
    if (const auto* node = root.get("case")) {
        if (const auto* name = node->as_string()) {
            return name->get();
        }
        throw InputError(fmt::format("{}:{}: key 'case': expected a string, got {}", file.string(),
                                     node->source().begin.line, node_type_name(*node)));
    }
    return std::nullopt;
}

} // namespace ecc
