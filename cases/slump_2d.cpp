// slump-2d (cases.md, "Slump flow"): cone 0.1 / 0.2 / 0.3 m (top / bottom / height),
// 2D, dx = 0.002 m, on a plate 1.2 m wide. The case is cases/slump_case.cpp.
#include "cases/slump_case.hpp"

namespace ecc {
namespace {

const RegisterSceneCase registered{
    slump_case({.name = "slump-2d",
                .description = "Slump cone, 2D: spread, Gamma, t500, flow-stop time",
                .dimension = 2,
                .cone = {.top_diameter = 0.1,
                         .bottom_diameter = 0.2,
                         .height = 0.3,
                         .plate_width = 1.2,
                         .lift_speed = 0.1,
                         .lift_clearance = 0.3},
                .dx = 0.002,
                .output_interval = 0.1,
                .fibre_count = 210}),
    slump_scene_builder(2)};

} // namespace
} // namespace ecc
