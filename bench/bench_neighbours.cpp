// Neighbour structure: build (keys, counting sort, reorder of every field, cell ranges)
// and a reference pair query, on a 3D lattice with jitter.
//
// Particles: k^3 lattice points (k = round(cbrt(N)): 10648, 97336, 1000000), spacing dx,
// each moved by a uniform jitter of +-0.1 dx; h = 1.5 dx, support 2h = 3 dx, default skin
// (0.02 * 2h), so the cell edge is 3.06 dx. Items are particles.
#include <cmath>
#include <cstdint>
#include <map>
#include <random>

#include <benchmark/benchmark.h>
#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_reduce.h>

#include "neighbours/cell_grid.hpp"

namespace {

using ecc::CellGrid;
using ecc::Particles;
using ecc::Real;

constexpr Real dx = 1;
constexpr Real jitter = 0.1 * dx;
constexpr Real support = 3 * dx; // 2h at h = 1.5 dx

int lattice_side(std::int64_t n) {
    return static_cast<int>(std::lround(std::cbrt(n)));
}

// Built once per size, in lattice (creation) order: x fastest.
const Particles& jittered_lattice(int side) {
    static std::map<int, Particles> cache;
    auto it = cache.find(side);
    if (it == cache.end()) {
        Particles particles(3);
        particles.reserve(std::size_t(side) * side * side);
        std::mt19937 random(42);
        std::uniform_real_distribution<Real> shake(-jitter, jitter);
        for (int k = 0; k < side; ++k) {
            for (int j = 0; j < side; ++j) {
                for (int i = 0; i < side; ++i) {
                    const std::array<Real, 3> position{
                        i * dx + shake(random), j * dx + shake(random), k * dx + shake(random)};
                    particles.add(ecc::Kind::mortar, position, 1000, 1);
                }
            }
        }
        it = cache.emplace(side, std::move(particles)).first;
    }
    return it->second;
}

CellGrid<3> grid_for(int side) {
    const Real lo = -jitter, hi = (side - 1) * dx + jitter;
    return CellGrid<3>({lo, lo, lo}, {hi, hi, hi}, support, ecc::default_neighbour_skin(support));
}

// Args: particle count, threads. The first build of a case: particles in lattice order.
void BM_BuildFromLatticeOrder(benchmark::State& state) {
    const int side = lattice_side(state.range(0));
    tbb::global_control threads(tbb::global_control::max_allowed_parallelism,
                                static_cast<std::size_t>(state.range(1)));
    const Particles& lattice = jittered_lattice(side);
    CellGrid<3> grid = grid_for(side);
    for (auto _ : state) {
        state.PauseTiming();
        Particles particles = lattice;
        state.ResumeTiming();
        grid.build(particles);
        benchmark::DoNotOptimize(grid.cell_start().data());
    }
    state.SetItemsProcessed(state.iterations() * std::int64_t(lattice.size()));
}

// A re-sort in the step loop: the particles are already in Morton order (the common case).
void BM_RebuildSorted(benchmark::State& state) {
    const int side = lattice_side(state.range(0));
    tbb::global_control threads(tbb::global_control::max_allowed_parallelism,
                                static_cast<std::size_t>(state.range(1)));
    Particles particles = jittered_lattice(side);
    CellGrid<3> grid = grid_for(side);
    grid.build(particles);
    for (auto _ : state) {
        grid.build(particles);
        benchmark::DoNotOptimize(grid.cell_start().data());
    }
    state.SetItemsProcessed(state.iterations() * std::int64_t(particles.size()));
}

// Reference query: every ordered pair within the support, found through the neighbour
// ranges, parallel over blocks of consecutive cells (plain scalar loop).
void BM_CountPairs(benchmark::State& state) {
    const int side = lattice_side(state.range(0));
    tbb::global_control threads(tbb::global_control::max_allowed_parallelism,
                                static_cast<std::size_t>(state.range(1)));
    Particles particles = jittered_lattice(side);
    CellGrid<3> grid = grid_for(side);
    grid.build(particles);
    const Real* x = particles.x[0].data();
    const Real* y = particles.x[1].data();
    const Real* z = particles.x[2].data();
    std::int64_t pairs = 0;
    std::int64_t candidates = 0;
    for (auto _ : state) {
        using Counts = std::pair<std::int64_t, std::int64_t>;
        const Counts counts = tbb::parallel_reduce(
            tbb::blocked_range<std::size_t>(0, grid.cell_count(), 64), Counts{0, 0},
            [&](const tbb::blocked_range<std::size_t>& cells, Counts c) {
                for (std::size_t cell = cells.begin(); cell != cells.end(); ++cell) {
                    const auto own = grid.particle_range(cell);
                    grid.for_each_neighbour_range(
                        cell, [&](std::uint32_t begin, std::uint32_t end, const auto&) {
                            for (std::uint32_t a = own.begin; a != own.end; ++a) {
                                std::int64_t inside = 0;
                                for (std::uint32_t b = begin; b != end; ++b) {
                                    const Real rx = x[a] - x[b], ry = y[a] - y[b], rz = z[a] - z[b];
                                    inside += rx * rx + ry * ry + rz * rz < support * support;
                                }
                                c.first += inside;
                            }
                            c.second += std::int64_t(own.size()) * (end - begin);
                        });
                }
                return c;
            },
            [](Counts a, Counts b) {
                return Counts{a.first + b.first, a.second + b.second};
            });
        pairs = counts.first - std::int64_t(particles.size()); // minus a == b
        candidates = counts.second;
        benchmark::DoNotOptimize(pairs);
    }
    state.SetItemsProcessed(state.iterations() * std::int64_t(particles.size()));
    state.counters["neighbours_per_particle"] = Real(pairs) / particles.size();
    state.counters["candidates_per_particle"] = Real(candidates) / particles.size();
    state.counters["candidates_per_second"] =
        benchmark::Counter(Real(candidates), benchmark::Counter::kIsIterationInvariantRate);
}

void build_arguments(benchmark::internal::Benchmark* b) {
    for (const int threads : {1, 2}) {
        for (const std::int64_t n : {10'000, 100'000, 1'000'000}) {
            b->Args({n, threads});
        }
    }
}

BENCHMARK(BM_BuildFromLatticeOrder)
    ->Apply(build_arguments)
    ->ArgNames({"particles", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_RebuildSorted)
    ->Apply(build_arguments)
    ->ArgNames({"particles", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_CountPairs)
    ->Args({100'000, 2})
    ->Args({1'000'000, 2})
    ->ArgNames({"particles", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

} // namespace

BENCHMARK_MAIN();
