#include "app/case_registry.hpp"

#include <algorithm>
#include <stdexcept>

namespace ecc {

CaseRegistry& CaseRegistry::instance() {
    static CaseRegistry registry;
    return registry;
}

void CaseRegistry::add(CaseDefinition definition) {
    if (find(definition.name) != nullptr) {
        throw std::logic_error("case registered twice: " + definition.name);
    }
    cases_.push_back(std::move(definition));
    std::sort(cases_.begin(), cases_.end(),
              [](const CaseDefinition& a, const CaseDefinition& b) { return a.name < b.name; });
}

const CaseDefinition* CaseRegistry::find(std::string_view name) const {
    auto it = std::find_if(cases_.begin(), cases_.end(),
                           [name](const CaseDefinition& c) { return c.name == name; });
    return it == cases_.end() ? nullptr : &*it;
}

} // namespace ecc
