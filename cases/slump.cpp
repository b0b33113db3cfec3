// slump (cases.md, "Slump flow"): cone 0.1 / 0.2 / 0.3 m (top / bottom / height),
// 3D, dx = 0.004 m, on a plate 1.0 m wide. The case is cases/slump_case.cpp.
#include "cases/slump_case.hpp"

namespace ecc {
namespace {

const RegisterSceneCase registered{
    slump_case({.name = "slump",
                .description = "Slump cone, 3D: spread, Gamma, t500, flow-stop time",
                .dimension = 3,
                .cone = {.top_diameter = 0.1,
                         .bottom_diameter = 0.2,
                         .height = 0.3,
                         .plate_width = 1.0,
                         .lift_speed = 0.1,
                         .lift_clearance = 0.3},
                .dx = 0.004,
                .output_interval = 0.25,
                .fibre_count = -1}),
    slump_scene_builder(3)};

} // namespace
} // namespace ecc
