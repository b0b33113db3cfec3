// Kernel evaluation, scalar against SIMD: the kernel sum S_a = sum_b V_b W_ab over every
// candidate of the 27 neighbouring cells (cubic spline, 3D, jittered lattice at
// h = 1.5 dx, cell edge 2h + skin), at 1e4, 1e5 and 1e6 particles, on 2 threads.
// The neighbour structure is built once, outside the timing.
#include <cmath>
#include <random>

#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include "neighbours/cell_grid.hpp"
#include "sph/kernel_sum.hpp"
#include "sph/kernels.hpp"

namespace {

using namespace ecc;

struct Scene {
    Particles particles{3};
    std::vector<Real> volume, sum;
    CellGrid<3> grid;
    CubicSplineKernel<3> kernel;
    std::size_t candidates = 0;

    explicit Scene(std::size_t n_target)
        : grid({0, 0, 0}, {1, 1, 1}, 1, 0), kernel(1.5 * spacing(n_target)) {
        const auto n = static_cast<int>(std::lround(std::cbrt(static_cast<double>(n_target))));
        const Real dx = spacing(n_target);
        std::mt19937_64 random(1);
        std::uniform_real_distribution<Real> jitter(-0.1 * dx, 0.1 * dx);
        for (int k = 0; k < n * n * n; ++k) {
            const Real x[3] = {(k % n + 0.5) * dx + jitter(random),
                               ((k / n) % n + 0.5) * dx + jitter(random),
                               (k / (n * n) + 0.5) * dx + jitter(random)};
            particles.add(Kind::mortar, x, 1000.0, 1000.0 * dx * dx * dx);
        }
        const Real support = kernel.support_radius();
        grid = CellGrid<3>({-dx, -dx, -dx}, {1 + dx, 1 + dx, 1 + dx}, support,
                           default_neighbour_skin(support));
        grid.build(particles);
        volume.assign(particles.size(), dx * dx * dx);
        sum.assign(particles.size(), 0);
        for (std::size_t c = 0; c < grid.cell_count(); ++c) {
            std::size_t around = 0;
            grid.for_each_neighbour_range(
                c, [&](ParticleIndex b, ParticleIndex e, const auto&) { around += e - b; });
            candidates += around * grid.particle_range(c).size();
        }
    }
    static Real spacing(std::size_t n_target) {
        return 1.0 / std::round(std::cbrt(static_cast<double>(n_target)));
    }
};

template <bool Simd>
void BM_KernelSum(benchmark::State& state) {
    tbb::global_control threads(tbb::global_control::max_allowed_parallelism, 2);
    Scene scene(static_cast<std::size_t>(state.range(0)));
    for (auto _ : state) {
        if constexpr (Simd) {
            kernel_sum_simd(scene.particles, scene.grid, scene.kernel, scene.volume, scene.sum);
        } else {
            kernel_sum_scalar(scene.particles, scene.grid, scene.kernel, scene.volume, scene.sum);
        }
        benchmark::DoNotOptimize(scene.sum.data());
        benchmark::ClobberMemory();
    }
    state.counters["particles"] = static_cast<double>(scene.particles.size());
    state.counters["candidate_pairs_per_s"] = benchmark::Counter(
        static_cast<double>(scene.candidates), benchmark::Counter::kIsIterationInvariantRate);
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(scene.particles.size()));
}

BENCHMARK(BM_KernelSum<false>)
    ->Name("KernelSum/scalar")
    ->Arg(10000)
    ->Arg(100000)
    ->Arg(1000000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_KernelSum<true>)
    ->Name("KernelSum/simd")
    ->Arg(10000)
    ->Arg(100000)
    ->Arg(1000000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

} // namespace

BENCHMARK_MAIN();
