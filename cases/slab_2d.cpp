// slab-2d (cases.md, "Casting into beam moulds"): the casting in 2D at dx = 2 mm, a mould
// 1600 mm long and 150 mm deep fed by a funnel box 300 mm wide filled to 640 mm (assumed:
// it holds the source's ~48.1k particles), its lid 200 mm above the mould floor, with 400
// fibres; casting at the end (C1) or in the middle (C2). The case is
// cases/casting_case.cpp.
#include "cases/casting_case.hpp"

namespace ecc {
namespace {

FunnelMould slab_feed() {
    FunnelMould f;
    f.mould_length = 1.6;
    f.mould_depth = 0.15;
    f.funnel_length = 0.3;
    f.fill_height = 0.64;
    f.lid_height = 0.2;
    return f;
}

const RegisterSceneCase registered{
    casting_case({.name = "slab-2d",
                  .description = "Casting of a slab, 2D: fibre orientation per section",
                  .dimension = 2,
                  .casting = slab_feed(),
                  .output_interval = 0.1,
                  .fibre_count = 400}),
    casting_scene_builder(2)};

} // namespace
} // namespace ecc
