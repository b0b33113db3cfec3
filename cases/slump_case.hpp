#pragma once
// The slump-flow cases (cases.md, "Slump flow"): slump-mini-2d, slump-2d, slump-mini,
// slump. One definition for the four; each case file gives its cone, resolution and fibres.
#include <string>

#include "cases/case_scenes.hpp"
#include "scene/slump_cone.hpp"

namespace ecc {

struct SlumpCaseDefaults {
    std::string name;
    std::string description;
    int dimension = 2;
    SlumpCone cone;
    Real dx = 0.002;
    Real output_interval = 0.1;
    std::int64_t fibre_count = -1; // 2D cases fix it; -1: from V_f
};

CaseDefinition slump_case(const SlumpCaseDefaults& defaults);
SceneBuilder slump_scene_builder(int dimension);

} // namespace ecc
