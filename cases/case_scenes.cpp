#include "cases/case_scenes.hpp"

#include <utility>

namespace ecc {

namespace {

std::vector<std::pair<std::string, SceneBuilder>>& scene_builders() {
    static std::vector<std::pair<std::string, SceneBuilder>> builders;
    return builders;
}

} // namespace

const SceneBuilder* find_case_scene(std::string_view case_name) {
    for (const auto& [name, builder] : scene_builders()) {
        if (name == case_name) {
            return &builder;
        }
    }
    return nullptr;
}

std::vector<std::string> case_scene_names() {
    std::vector<std::string> names;
    for (const auto& entry : scene_builders()) {
        names.push_back(entry.first);
    }
    return names;
}

RegisterSceneCase::RegisterSceneCase(CaseDefinition definition, SceneBuilder builder) {
    scene_builders().emplace_back(definition.name, std::move(builder));
    CaseRegistry::instance().add(std::move(definition));
}

} // namespace ecc
