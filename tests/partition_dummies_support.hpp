#pragma once
// The U-box partition as dummy walls, for the tests of its faces and edge: 10 mm thick
// (x = 0.1-0.11 m), 0.14 m wide, from its lower edge z = 0.19 m up to 0.4 m, a set of three
// layers per face (its two faces and its bottom face, each extruded).
#include <vector>

#include "boundary/dummy_sampling.hpp"
#include "boundary/wall_sampling.hpp"

namespace ecc::test {

struct PartitionGeometry {
    Real face = 0.1, thickness = 0.01, width = 0.14, lower_edge = 0.19, top = 0.4;
};

inline std::vector<BoundarySample> partition_dummies(Real dx, const PartitionGeometry& g = {}) {
    std::vector<BoundarySample> sheet;
    const Real l = g.face, r = g.face + g.thickness;
    for (const auto& face :
         {sample_axis_aligned_rectangle(0, -1, {l, 0, g.lower_edge}, {l, g.width, g.top}, dx),
          sample_axis_aligned_rectangle(0, 1, {r, 0, g.lower_edge}, {r, g.width, g.top}, dx),
          sample_axis_aligned_rectangle(2, -1, {l, 0, g.lower_edge}, {r, g.width, g.lower_edge},
                                        dx)}) {
        const auto layers = dummy_layers(face, dx, 3);
        sheet.insert(sheet.end(), layers.begin(), layers.end());
    }
    return sheet;
}

} // namespace ecc::test
