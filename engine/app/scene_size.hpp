#pragma once
// The size of a case's scene before it is built at the requested dx: a scene much finer
// than the case's default may not fit in memory, and its walls are sampled before the
// scene check (solver/scene_check.hpp) can count them.
#include "app/case_registry.hpp"

namespace ecc {

// For dx below twice the case's default: the scene is built in check mode at 4 times the
// default spacing and its count scaled to dx (fill particles as dx^-D, fibre particles as
// dx^-1, boundary particles as dx^-(D-1)). Throws InputError naming dx, with the figures,
// when the estimate exceeds the machine's memory and a second build at twice the default
// spacing confirms that the count grows with 1/dx (the kernel checks' lattices do not).
void check_scene_size(const CaseDefinition& definition, const Config& config, int threads);

} // namespace ecc
