// kernel-check-2d / kernel-check-3d: a resolution check, not a flow. A block of
// particles on a lattice (optionally jittered) at the case's dx and h/dx; for every
// interior particle the discrete kernel moments that the SPH sums rely on
// (model.md section 3): the kernel sum S = sum V W (ideally 1), the gradient sum
// h sum V grad W (ideally 0) and the moment M = sum V (r_b - r_a) (x) grad_a W (ideally
// I). Users run it to see what a choice of kernel, h/dx and particle disorder costs in
// consistency; the summary's indices report the worst interior values.
#include <algorithm>
#include <cmath>
#include <random>

#include <fmt/format.h>

#include "app/case_registry.hpp"
#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/particle_snapshot.hpp"
#include "io/pvd_index.hpp"
#include "neighbours/cell_grid.hpp"
#include "sph/kernel_sum.hpp"
#include "sph/kernels.hpp"
#include "sph/pair_loop.hpp"

namespace ecc {
namespace {

ParameterSchema kernel_check_parameters(int dimension) {
    ParameterSchema s;
    s.real("dx", dimension == 2 ? 0.002 : 0.004, "m", "lattice spacing", 1e-5, 1.0)
        .real("h_over_dx", dimension == 2 ? 1.3 : 1.5, "", "smoothing length over spacing", 0.5,
              4.0)
        .choice("kernel", "cubic_spline", {"cubic_spline", "wendland_c2"}, "smoothing kernel")
        .integer("lattice_count", dimension == 2 ? 40 : 20, "particles per side of the block", 4,
                 dimension == 2 ? 2000 : 200)
        .real("jitter", 0.0, "", "random offset per coordinate, as a fraction of dx", 0.0, 0.5)
        .real("rho0", 2065.0, "kg/m^3", "particle density (mass = rho0 dx^d)", 1.0, 1e5)
        .integer("seed", 1, "seed of the jitter", 0, 4294967295.0);
    return s;
}

template <int D>
Particles make_lattice(const Config& config) {
    const Real dx = config.real("dx");
    const auto n = static_cast<std::size_t>(config.integer("lattice_count"));
    const Real jitter = config.real("jitter") * dx;
    const Real rho0 = config.real("rho0");
    std::mt19937_64 random(static_cast<std::uint64_t>(config.integer("seed")));
    std::uniform_real_distribution<Real> offset(-1.0, 1.0);

    Particles p(D);
    const std::size_t total = D == 2 ? n * n : n * n * n;
    p.reserve(total);
    for (std::size_t k = 0; k < total; ++k) {
        std::size_t rest = k;
        Real position[D];
        for (int d = 0; d < D; ++d) {
            position[d] = (static_cast<Real>(rest % n) + 0.5) * dx + jitter * offset(random);
            rest /= n;
        }
        p.add(Kind::mortar, position, rho0, rho0 * std::pow(dx, D));
    }
    return p;
}

struct Moments {
    std::vector<Real> gradient_sum; // |h sum V grad W|
    std::vector<Real> moment_error; // max_ij |M_ij - delta_ij|
    std::vector<Real> neighbours;   // particles within the support, a excluded
};

template <int D, class Kernel>
Moments kernel_moments(const Particles& p, const CellGrid<D>& grid, const Kernel& w,
                       std::span<const Real> volume) {
    Moments m{std::vector<Real>(p.size()), std::vector<Real>(p.size()),
              std::vector<Real>(p.size())};
    const Real support2 = w.support_radius() * w.support_radius();
    pair_loop::for_each_particle(grid, [&](ParticleIndex a, std::size_t cell) {
        Real g[D] = {};
        Real moment[D][D] = {};
        int count = 0;
        grid.for_each_neighbour_range(
            cell, [&](ParticleIndex begin, ParticleIndex end, const std::array<Real, D>& shift) {
                for (ParticleIndex b = begin; b != end; ++b) {
                    const Real r2 = detail::squared_distance<D>(p, a, b, shift);
                    if (b == a || r2 > support2) {
                        continue;
                    }
                    ++count;
                    const Real f = volume[b] * w.gradient_factor(std::sqrt(r2));
                    for (int i = 0; i < D; ++i) {
                        const Real grad_i = f * (p.x[i][a] - (p.x[i][b] + shift[i]));
                        g[i] += grad_i;
                        for (int j = 0; j < D; ++j) {
                            moment[j][i] += (p.x[j][b] + shift[j] - p.x[j][a]) * grad_i;
                        }
                    }
                }
            });
        Real g2 = 0, error = 0;
        for (int i = 0; i < D; ++i) {
            g2 += g[i] * g[i];
            for (int j = 0; j < D; ++j) {
                error = std::max(error, std::abs(moment[i][j] - (i == j ? 1 : 0)));
            }
        }
        m.gradient_sum[a] = std::sqrt(g2) * w.h();
        m.moment_error[a] = error;
        m.neighbours[a] = count;
    });
    return m;
}

template <int D, class Kernel>
void run_kernel_check(RunContext& context, const Kernel& w) {
    const Config& config = context.config;
    const Real dx = config.real("dx");
    Particles p = make_lattice<D>(config);

    const Real extent = static_cast<Real>(config.integer("lattice_count")) * dx;
    const Real margin = 0.5 * dx + config.real("jitter") * dx;
    typename CellGrid<D>::Point lower, upper;
    lower.fill(-margin);
    upper.fill(extent + margin);
    CellGrid<D> grid(lower, upper, w.support_radius(), default_neighbour_skin(w.support_radius()));
    grid.build(p);

    std::vector<Real> volume(p.size()), sum(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) {
        volume[i] = p.mass[i] / p.rho[i];
    }
    kernel_sum_simd(p, grid, w, volume, sum);
    const Moments m = kernel_moments(p, grid, w, volume);

    // Interior: the full support lies inside the block (whatever the jitter).
    std::vector<Real> interior(p.size());
    const Real inset = w.support_radius() + margin;
    Real sum_min = INFINITY, sum_max = -INFINITY, gradient_max = 0, moment_max = 0;
    double neighbour_total = 0;
    std::size_t interior_count = 0;
    for (std::size_t a = 0; a < p.size(); ++a) {
        bool inside = true;
        for (int d = 0; d < D; ++d) {
            inside = inside && p.x[d][a] >= inset && p.x[d][a] <= extent - inset;
        }
        interior[a] = inside ? 1 : 0;
        if (!inside) {
            continue;
        }
        ++interior_count;
        sum_min = std::min(sum_min, sum[a]);
        sum_max = std::max(sum_max, sum[a]);
        gradient_max = std::max(gradient_max, m.gradient_sum[a]);
        moment_max = std::max(moment_max, m.moment_error[a]);
        neighbour_total += m.neighbours[a];
    }
    if (interior_count == 0) {
        throw InputError(fmt::format("key 'lattice_count': {} particles per side leave no "
                                     "interior particle at h/dx = {} (need > {})",
                                     config.integer("lattice_count"), config.real("h_over_dx"),
                                     std::ceil(2 * inset / dx)));
    }

    RunSummary& s = context.summary;
    s.dimension = D;
    s.particles = count_particles(p);
    s.dx = dx;
    s.h = w.h();
    s.indices["interior_particles"] = static_cast<double>(interior_count);
    s.indices["neighbours_mean"] = neighbour_total / static_cast<double>(interior_count);
    s.indices["kernel_sum_min"] = sum_min;
    s.indices["kernel_sum_max"] = sum_max;
    s.indices["kernel_gradient_sum_max"] = gradient_max;
    s.indices["moment_error_max"] = moment_max;
    if (context.check_only) {
        return;
    }
    context.open_output();
    create_output_directory(context.out_dir / "snapshots");
    write_particle_snapshot(context.out_dir / "snapshots" / "step_000000.vtu", p,
                            {{"kernel_sum", sum},
                             {"kernel_gradient_sum", m.gradient_sum},
                             {"moment_error", m.moment_error},
                             {"neighbours", m.neighbours},
                             {"interior", interior}});
    PvdIndex index;
    index.add(0.0, "snapshots/step_000000.vtu");
    index.write(context.out_dir / "snapshots.pvd");
}

template <int D>
void run(RunContext& context) {
    const Real h = context.config.real("h_over_dx") * context.config.real("dx");
    if (context.config.text("kernel") == "wendland_c2") {
        run_kernel_check<D>(context, WendlandC2Kernel<D>(h));
    } else {
        run_kernel_check<D>(context, CubicSplineKernel<D>(h));
    }
}

const RegisterCase kernel_check_2d{{
    .name = "kernel-check-2d",
    .description = "Resolution check: kernel moments on a particle lattice, 2D",
    .parameters = [] { return kernel_check_parameters(2); },
    .run = run<2>,
}};

const RegisterCase kernel_check_3d{{
    .name = "kernel-check-3d",
    .description = "Resolution check: kernel moments on a particle lattice, 3D",
    .parameters = [] { return kernel_check_parameters(3); },
    .run = run<3>,
}};

} // namespace
} // namespace ecc
