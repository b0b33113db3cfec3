// ubox (cases.md, "U-box"): three 13 mm bars, 43 mm apart, in the gate opening. The case
// is cases/ubox_case.cpp.
#include "cases/ubox_case.hpp"

namespace ecc {
namespace {

const RegisterSceneCase registered{
    ubox_case("ubox", "U-box with three bars: H, L = 2H/H0, fibres passed and held at the bars", 3),
    ubox_scene_builder()};

} // namespace
} // namespace ecc
