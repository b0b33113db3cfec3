// The cases that shared/spec/cases.md and the solver's verification set name but that
// cannot run yet. Each moves to its own file in cases/ when it is built (and leaves
// this list: the registry refuses a name registered twice).
#include "app/case_registry.hpp"

namespace ecc {
namespace {

const bool planned_registered = [] {
    const std::string periodic = "periodic boundaries in the solver";
    const std::string fresh_ecc = "its geometry, moving parts, monitors and indices";
    for (PlannedCase c : std::vector<PlannedCase>{
             {"poiseuille-2d", "Verification: Newtonian flow between plates", periodic},
             {"bingham-poiseuille-2d", "Verification: Cross-model flow between plates", periodic},
             {"couette-2d", "Verification: imposed simple shear", periodic},
             {"slump-mini-2d", "Mini slump cone, 2D", fresh_ecc},
             {"slump-2d", "Slump cone, 2D", fresh_ecc},
             {"slump-mini", "Mini slump cone, 3D", fresh_ecc},
             {"slump", "Slump cone, 3D", fresh_ecc},
             {"vfunnel", "Mortar V-funnel", fresh_ecc},
             {"ubox", "U-box with three bars", fresh_ecc},
             {"ubox-nobars", "U-box without bars", fresh_ecc},
             {"beam", "Casting of the 340x120x50 beam", fresh_ecc},
             {"beam-t30", "Casting of a 30 mm deep beam", fresh_ecc},
             {"beam-t50", "Casting of a 50 mm deep beam", fresh_ecc},
             {"beam-t100", "Casting of a 100 mm deep beam", fresh_ecc},
             {"slab-2d", "Casting of a slab, 2D", fresh_ecc},
         }) {
        CaseRegistry::instance().add_planned(std::move(c));
    }
    return true;
}();

} // namespace
} // namespace ecc
