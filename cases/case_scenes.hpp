#pragma once
// The scenes of the workability tests and castings (cases.md), buildable from a resolved
// configuration without running them: the scene tests count their particles and check
// their geometry. Each case registers its scene builder beside its definition.
#include <functional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "app/case_registry.hpp"
#include "solver/flow_scene.hpp"

namespace ecc {

using AnyFlowScene = std::variant<FlowScene<2>, FlowScene<3>>;
using SceneBuilder = std::function<AnyFlowScene(const Config&)>;

// The builder of a case's scene, or nullptr.
const SceneBuilder* find_case_scene(std::string_view case_name);
// The cases with a registered scene, in registration order.
std::vector<std::string> case_scene_names();

// A static object of this type registers a case and its scene:
//   const RegisterSceneCase registered{definition, builder};
struct RegisterSceneCase {
    RegisterSceneCase(CaseDefinition definition, SceneBuilder builder);
};

} // namespace ecc
