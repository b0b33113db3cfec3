// slump-mini-2d (cases.md, "Slump flow"): cone 0.07 / 0.1 / 0.06 m (top / bottom / height),
// 2D, dx = 0.002 m, on a plate 0.4 m wide. The case is cases/slump_case.cpp.
#include "cases/slump_case.hpp"

namespace ecc {
namespace {

const RegisterSceneCase registered{
    slump_case({.name = "slump-mini-2d",
                .description = "Mini slump cone, 2D: spread, Gamma, flow-stop time",
                .dimension = 2,
                .cone = {.top_diameter = 0.07,
                         .bottom_diameter = 0.1,
                         .height = 0.06,
                         .plate_width = 0.4,
                         .lift_speed = 0.1,
                         .lift_clearance = 0.06},
                .dx = 0.002,
                .output_interval = 0.05,
                .fibre_count = 30}),
    slump_scene_builder(2)};

} // namespace
} // namespace ecc
