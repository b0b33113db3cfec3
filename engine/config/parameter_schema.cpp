#include "config/parameter_schema.hpp"

#include <algorithm>
#include <stdexcept>

namespace ecc {

ParameterSchema& ParameterSchema::add(ParameterSpec spec) {
    if (find(spec.key) != nullptr) {
        throw std::logic_error("parameter declared twice: " + spec.key);
    }
    specs_.push_back(std::move(spec));
    return *this;
}

ParameterSchema& ParameterSchema::real(std::string key, double value, std::string unit,
                                       std::string description, std::optional<double> min,
                                       std::optional<double> max) {
    return add({std::move(key),
                ValueType::real,
                value,
                std::move(unit),
                std::move(description),
                min,
                max,
                {}});
}

ParameterSchema& ParameterSchema::integer(std::string key, std::int64_t value,
                                          std::string description, std::optional<double> min,
                                          std::optional<double> max) {
    return add(
        {std::move(key), ValueType::integer, value, "", std::move(description), min, max, {}});
}

ParameterSchema& ParameterSchema::boolean(std::string key, bool value, std::string description) {
    return add({std::move(key), ValueType::boolean, value, "", std::move(description), {}, {}, {}});
}

ParameterSchema& ParameterSchema::choice(std::string key, std::string value,
                                         std::vector<std::string> choices,
                                         std::string description) {
    if (std::find(choices.begin(), choices.end(), value) == choices.end()) {
        throw std::logic_error("default of " + key + " is not one of its choices");
    }
    return add({std::move(key),
                ValueType::choice,
                std::move(value),
                "",
                std::move(description),
                {},
                {},
                std::move(choices)});
}

ParameterSchema& ParameterSchema::text(std::string key, std::string value,
                                       std::string description) {
    return add({std::move(key),
                ValueType::text,
                std::move(value),
                "",
                std::move(description),
                {},
                {},
                {}});
}

const ParameterSpec* ParameterSchema::find(std::string_view key) const {
    auto it = std::find_if(specs_.begin(), specs_.end(),
                           [key](const ParameterSpec& s) { return s.key == key; });
    return it == specs_.end() ? nullptr : &*it;
}

} // namespace ecc
