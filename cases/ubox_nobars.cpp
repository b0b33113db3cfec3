// ubox-nobars (cases.md, "U-box"): the U-box without bars. The case is cases/ubox_case.cpp.
#include "cases/ubox_case.hpp"

namespace ecc {
namespace {

const RegisterSceneCase registered{
    ubox_case("ubox-nobars", "U-box without bars: H, L = 2H/H0, fibres passed", 0),
    ubox_scene_builder()};

} // namespace
} // namespace ecc
