#pragma once
// The U-box cases (cases.md, "U-box"): ubox (three bars) and ubox-nobars. One definition
// for both; each case file gives its bar count.
#include <string>

#include "cases/case_scenes.hpp"

namespace ecc {

CaseDefinition ubox_case(const std::string& name, const std::string& description, int bars);
SceneBuilder ubox_scene_builder();

} // namespace ecc
