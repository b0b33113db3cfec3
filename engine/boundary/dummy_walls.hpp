#pragma once
// The dummy-particle wall (walls.md section 1; Adami, Hu & Adams 2012, eqs. 22-23 and
// 27-28 there): once the fluid's pressure is known, every dummy w gets from its fluid and
// fibre neighbours f (W_wf the plain kernel, r_wf = r_w - r_f)
//
//     p_w   = ( sum_f p_f W_wf + (g - a_wall) . sum_f rho_f r_wf W_wf ) / sum_f W_wf
//     rho_w = rho0 (p_w / B + 1)^(1/gamma)            (the Tait law inverted)
//     v*_w  = 2 v_wall - sum_f v_f W_wf / sum_f W_wf  (no slip)
//     v*_w  with the interface law: its normal part as above, its tangential part from the
//           fitted wall profile (boundary/wall_slip.hpp)
//
// and a dummy with no fluid neighbour p_w = 0, rho_w = rho0, v*_w = v_wall. The passes then
// read a dummy as any neighbour, from rows of the fluid's layout (x, v*, rho_w, m_w) plus a
// row of its own terms (p_w / rho_w^2, v_wall).
//
// Choices where walls.md is silent:
// - p_w is clipped at 0 from below: a dummy under tension would hold free-surface fluid to
//   the wall.
// - a_wall = 0: the parts of the cases move at constant speed (lift, gate) or not at all.
// - a removed part's dummies (acting = 0) carry zero mass, so they drop out of every sum.
// - continuity and the strain rate see the dummy at v*_w (PySPH's Adami scheme), so the
//   gradient pass treats it as a fluid neighbour; the artificial viscosity sees v_wall.
#include <algorithm>
#include <array>
#include <type_traits>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "boundary/boundary_particles.hpp"
#include "boundary/wall_slip.hpp"
#include "core/aligned_vector.hpp"
#include "core/real.hpp"
#include "neighbours/neighbour_list.hpp"
#include "sph/equation_of_state.hpp"
#include "sph/pair_loop.hpp"

namespace ecc {

// A dummy's own terms, one row of eight per dummy: p_w / rho_w^2, then v_wall.
template <int D>
class DummyTerms {
public:
    static constexpr int width = 8;
    static constexpr int pressure_column = 0;
    static constexpr int wall_velocity_column = 1;

    struct Row {
        Real pressure_term;
        std::array<Real, D> wall_velocity;
    };
    template <class T>
    struct Fields {
        T pressure_term;
        std::array<T, D> wall_velocity;
        [[gnu::always_inline]] static Fields from_columns(const T* column) {
            Fields out;
            out.pressure_term = column[pressure_column];
            for (int d = 0; d < D; ++d) {
                out.wall_velocity[d] = column[wall_velocity_column + d];
            }
            return out;
        }
    };

    void resize(std::size_t n) { rows_.resize(width * n); }
    // Row k whole (the padding set to 0), so that resize() need not clear the rows.
    void write(std::size_t k, const Row& r) {
        Real* row = rows_.data() + width * k;
        row[pressure_column] = r.pressure_term;
        for (int d = 0; d < D; ++d) {
            row[wall_velocity_column + d] = r.wall_velocity[d];
        }
        for (int c = wall_velocity_column + D; c < width; ++c) {
            row[c] = 0;
        }
    }
    const Real* row(ParticleIndex k) const { return rows_.data() + width * std::size_t{k}; }
    const Real* rows() const { return rows_.data(); }

private:
    AlignedVector<Real> rows_;
};

// The dummy walls as the passes read them: for each fluid particle its dummies (a list
// that is empty with repulsive walls), their rows and their terms.
template <int D>
struct DummyNeighbours {
    const NeighbourList<D>& list;
    const pair_loop::PackedNeighbours<D>& rows;
    const DummyTerms<D>& terms;
};

template <int D>
class DummyWalls {
public:
    // The fluid as the extrapolation reads it: packed rows, pressure, and (for the
    // interface law) the last evaluation's effective viscosity.
    struct Fluid {
        const pair_loop::PackedNeighbours<D>& rows;
        const AlignedVector<Real>& pressure;
        const AlignedVector<Real>& viscosity;
    };

    // From the fluid, through `sources` (each dummy's fluid neighbours), for the walls'
    // current positions and velocities; `slip` is NoSlip or InterfaceSlip.
    template <class Kernel, class Slip>
    void extrapolate(const BoundaryParticles& walls, const NeighbourList<D>& sources,
                     const Fluid& fluid, const Kernel& w, const TaitEquationOfState& eos,
                     const std::array<Real, D>& body_force, Real dummy_mass, const Slip& slip) {
        const std::size_t n = walls.size();
        pressure_.resize(n);
        density_.resize(n);
        for (int d = 0; d < D; ++d) {
            velocity_[d].resize(n);
        }
        terms_.resize(n);
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 1024),
                          [&](const tbb::blocked_range<std::size_t>& r) {
                              for (std::size_t k = r.begin(); k != r.end(); ++k) {
                                  extrapolate_one(walls, sources, fluid, w, eos, body_force, slip,
                                                  k);
                              }
                          });
        rows_.pack_rows(n, [&](std::size_t k, std::array<Real, D>& x, std::array<Real, D>& v,
                               Real& rho, Real& mass) {
            for (int d = 0; d < D; ++d) {
                x[d] = walls.x[d][k];
                v[d] = velocity_[d][k];
            }
            rho = density_[k];
            mass = walls.acting[k] * dummy_mass;
        });
    }

    // The dummies as neighbours: x, v*_w, rho_w, m_w (0 once the part is removed).
    const pair_loop::PackedNeighbours<D>& neighbours() const { return rows_; }
    const DummyTerms<D>& terms() const { return terms_; }
    const AlignedVector<Real>& pressure() const { return pressure_; }

private:
    struct NoMoments {};

    template <class Kernel, class Slip>
    void extrapolate_one(const BoundaryParticles& walls, const NeighbourList<D>& sources,
                         const Fluid& fluid, const Kernel& w, const TaitEquationOfState& eos,
                         const std::array<Real, D>& body_force, [[maybe_unused]] const Slip& slip,
                         std::size_t k) {
        using T = pair_loop::Batch;
        constexpr bool slips = std::is_same_v<Slip, InterfaceSlip>;
        std::array<Real, D> xw, normal, v_wall;
        for (int d = 0; d < D; ++d) {
            xw[d] = walls.x[d][k];
            normal[d] = walls.normal[d][k];
            v_wall[d] = walls.v[d][k];
        }
        [[maybe_unused]] std::conditional_t<slips, SlipMoments<D>, NoMoments> moments;
        T weight(0), pressure(0);
        std::array<T, D> hydrostatic, velocity;
        hydrostatic.fill(T(0));
        velocity.fill(T(0));
        pair_loop::for_each_neighbour(
            sources, static_cast<ParticleIndex>(k),
            [&](const pair_loop::Gathered& f, const auto& shift) {
                const auto nb = pair_loop::load_fields<T>(fluid.rows, f);
                std::array<T, D> r; // r_wf = r_w - r_f
                T r2(0);
                for (int d = 0; d < D; ++d) {
                    r[d] = T(xw[d] - shift[d]) - nb.x[d];
                    r2 = r2 + r[d] * r[d];
                }
                const T kernel = w.value(xsimd::sqrt(r2));
                weight = weight + kernel;
                pressure = pressure + pair_loop::load<T>(fluid.pressure, f) * kernel;
                for (int d = 0; d < D; ++d) {
                    hydrostatic[d] = hydrostatic[d] + nb.rho * r[d] * kernel;
                    velocity[d] = velocity[d] + nb.v[d] * kernel;
                }
                if constexpr (slips) { // z: the height above the face, -r . n - depth
                    T z(-walls.depth[k]);
                    for (int d = 0; d < D; ++d) {
                        z = z - r[d] * normal[d];
                    }
                    moments.add(kernel, z, nb.v, pair_loop::load<T>(fluid.viscosity, f));
                }
            });
        const Real sum = pair_loop::total(weight);
        typename DummyTerms<D>::Row row;
        row.wall_velocity = v_wall;
        if (!(sum > 0)) {
            pressure_[k] = 0;
            density_[k] = eos.rho0();
            for (int d = 0; d < D; ++d) {
                velocity_[d][k] = v_wall[d];
            }
        } else {
            Real p = pair_loop::total(pressure);
            for (int d = 0; d < D; ++d) {
                p += body_force[d] * pair_loop::total(hydrostatic[d]);
                velocity_[d][k] = 2 * v_wall[d] - pair_loop::total(velocity[d]) / sum;
            }
            if constexpr (slips) { // the tangential part: the wall profile at the dummy
                const WallProfile<D> profile = wall_profile<D>(moments, sum, normal, v_wall, slip);
                const Real depth = walls.depth[k];
                if (depth <= 4 * profile.mean_height) {
                    const std::array<Real, D> u = profile.at(-depth);
                    Real mirror_n = 0, wall_n = 0;
                    for (int d = 0; d < D; ++d) {
                        mirror_n += velocity_[d][k] * normal[d];
                        wall_n += v_wall[d] * normal[d];
                    }
                    for (int d = 0; d < D; ++d) {
                        velocity_[d][k] =
                            mirror_n * normal[d] + v_wall[d] - wall_n * normal[d] + u[d];
                    }
                } else {
                    for (int d = 0; d < D; ++d) { // the mirror of the slipping wall
                        velocity_[d][k] += 2 * profile.slip[d];
                    }
                }
            }
            pressure_[k] = std::max(Real(0), p / sum);
            density_[k] = eos.density(pressure_[k]);
        }
        row.pressure_term = pressure_[k] / (density_[k] * density_[k]);
        terms_.write(k, row);
    }

    AlignedVector<Real> pressure_, density_;
    std::array<AlignedVector<Real>, D> velocity_;
    pair_loop::PackedNeighbours<D> rows_;
    DummyTerms<D> terms_;
};

} // namespace ecc
