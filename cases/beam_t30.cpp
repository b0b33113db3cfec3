// beam-t30 (cases.md, "Casting into beam moulds"): mould 340 x 120 mm and 0.03 m deep, fed from a
// 96 x 92 mm funnel box (assumed) filled to 0.132 m, its lid 110 mm above the mould floor.
// The case is cases/casting_case.cpp.
#include "cases/casting_case.hpp"

namespace ecc {
namespace {

const RegisterSceneCase registered{
    casting_case({.name = "beam-t30",
                  .description = "Casting of a 30 mm deep beam: fibre orientation per section",
                  .dimension = 3,
                  .casting = casting_feed(0.03, 0.132),
                  .output_interval = 0.2}),
    casting_scene_builder(3)};

} // namespace
} // namespace ecc
