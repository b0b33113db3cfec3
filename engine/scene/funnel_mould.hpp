#pragma once
// Casting into a mould from a funnel box (cases.md, "Casting into beam moulds"): an open
// mould mould_length (x) by mould_width (y, 3D) by mould_depth (the specimen's depth T),
// its floor at z = 0 and x in [0, mould_length], y in [0, mould_width]; above it a vertical
// funnel box of inner footprint funnel_length (x) by funnel_width (y, centred in y) whose
// bottom is a lid lid_height above the mould floor. casting = end puts the funnel's far
// wall over the mould's end wall x = 0; casting = middle centres it over the mould. 2D
// (slab-2d) is the same in the (x, z) plane.
//
// Parts: "mould" (floor and walls; the walls rise to the lid's height, above the
// specimen's depth, so that nothing splashes out of the mould: the specimen is z <= T),
// "funnel" (its walls, from the lid up to 4 dx above the fill) and "lid" (released per
// `lid`: removed, or moved down at its speed over 4 dx, beyond the kernel support, then
// removed). Fill: the funnel to fill_height, whole lattice cells centred across the
// footprint (particles dx/2 from its walls), standing on the lid.
#include "analysis/fibre_chain.hpp"
#include "scene/scene_geometry.hpp"

namespace ecc {

enum class CastingPosition { end, middle };

struct FunnelMould {
    Real mould_length = 0.34; // m (x)
    Real mould_width = 0.12;  // m (y; 3D only)
    Real mould_depth = 0.05;  // T, m
    Real funnel_length = 0.096;
    Real funnel_width = 0.092; // m (y; 3D only)
    Real fill_height = 0.216;
    Real lid_height = 0.11; // the lid above the mould floor, m
    CastingPosition casting = CastingPosition::end;
    PartRelease lid;

    Real funnel_lower_x() const {
        return casting == CastingPosition::end ? 0 : 0.5 * (mould_length - funnel_length);
    }
    // The specimen: the mould's inside up to its depth (2D: y is [0, width] as given).
    analysis::SpecimenBox specimen(Real width) const;
};

template <int D>
SceneGeometry<D> funnel_mould_geometry(const FunnelMould& casting, Real dx);

} // namespace ecc
