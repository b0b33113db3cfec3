#include "measure/spread.hpp"

#include <algorithm>
#include <limits>

namespace ecc {

template <int D>
Real spread_diameter(const Particles& p, Real plate_z, Real support, Real dx) {
    constexpr int axes = D - 1; // the horizontal axes
    Real lo[axes], hi[axes];
    for (int d = 0; d < axes; ++d) {
        lo[d] = std::numeric_limits<Real>::infinity();
        hi[d] = -lo[d];
    }
    bool any = false;
    for (std::size_t a = 0; a < p.size(); ++a) {
        if (p.kind[a] == Kind::boundary || !(p.x[D - 1][a] - plate_z < support)) {
            continue;
        }
        any = true;
        for (int d = 0; d < axes; ++d) {
            lo[d] = std::min(lo[d], p.x[d][a]);
            hi[d] = std::max(hi[d], p.x[d][a]);
        }
    }
    if (!any) {
        return 0;
    }
    Real sum = 0;
    for (int d = 0; d < axes; ++d) {
        sum += hi[d] - lo[d] + dx;
    }
    return sum / axes;
}

template Real spread_diameter<2>(const Particles&, Real, Real, Real);
template Real spread_diameter<3>(const Particles&, Real, Real, Real);

} // namespace ecc
