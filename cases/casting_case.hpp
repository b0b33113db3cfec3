#pragma once
// The casting cases (cases.md, "Casting into beam moulds"): beam, beam-t30, beam-t50,
// beam-t100 (3D) and slab-2d. One definition for all; each case file gives its mould,
// feed and resolution.
#include <string>

#include "cases/case_scenes.hpp"
#include "scene/funnel_mould.hpp"

namespace ecc {

struct CastingCaseDefaults {
    std::string name;
    std::string description;
    int dimension = 3;
    FunnelMould casting;
    Real output_interval = 0.1;
    std::int64_t fibre_count = -1; // 2D fixes it; -1: from V_f
};

// The beams' feed: the default mould and funnel box with the specimen's depth T and the
// funnel's fill height.
inline FunnelMould casting_feed(Real mould_depth, Real fill_height) {
    FunnelMould f;
    f.mould_depth = mould_depth;
    f.fill_height = fill_height;
    return f;
}

CaseDefinition casting_case(const CastingCaseDefaults& defaults);
SceneBuilder casting_scene_builder(int dimension);

} // namespace ecc
