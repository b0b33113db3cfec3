// The settled column of tests/implicit/test_implicit_pressure.cpp at a dt you choose, for
// perf/incompressible/README.md ("What bounds the implicit step"). Prints, every 0.1 s, the
// largest speed, where it is, and the largest layer error of the lower half.
//
//   settle_column D dx rows t_end width dt [kernel] [splitting]
//     kernel: cubic (default) or wendland; splitting: plain (default) or incremental
//
// dt is forced through dt_max, with acceleration_cfl = 1 so that the acceleration rule
// stays above it. Build against a Release tree (libecc.a) from the repository root:
//   c++ -O3 -march=native -std=c++20 -DNDEBUG -DSPDLOG_COMPILED_LIB -DSPDLOG_FMT_EXTERNAL \
//     -DSPDLOG_SHARED_LIB -DFMT_SHARED -DTOML_HEADER_ONLY=0 -DTOML_SHARED_LIB=1 -Itests \
//     -Iengine -isystem /usr/include/eigen3 perf/incompressible/dt-bound/settle_column.cpp \
//     -o settle_column build/release/engine/libecc.a -ltbb -lspdlog -lfmt -ltomlplusplus -lz
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "measure/hydrostatic_pressure.hpp"
#include "solver/dummy_tank.hpp"
#include "solver/flow_solver.hpp"
#include "solver/solver_test_support.hpp"

namespace {

using namespace ecc;

template <int D>
int settle(Real dx, int rows, Real t_end, Real width, Real dt, bool wendland, bool incremental) {
    SolverSettings s = test::water(D, dx);
    if (wendland) {
        s.kernel = KernelType::wendland_c2;
    }
    s.wall_model = WallModel::dummy;
    s.density_filter_interval = 0;
    s.material.plastic_viscosity = 2.0;
    s.pressure_solver = PressureSolver::implicit;
    s.viscous_form = ViscousForm::pair;
    s.implicit_viscosity = true;
    s.acceleration_cfl = 1;
    s.dt_max = dt;
    s.incremental_pressure = incremental;
    FlowSolver<D> solver(test::dummy_tank<D>(s, width, rows), s);
    Real next = 0;
    while (solver.time() < t_end) {
        solver.step();
        const auto problem = solver.check_stability();
        const Particles& p = solver.fluid();
        Real fastest = 0;
        std::size_t at = 0;
        for (std::size_t a = 0; a < p.size(); ++a) {
            Real v2 = 0;
            for (int d = 0; d < D; ++d) {
                v2 += p.v[d][a] * p.v[d][a];
            }
            if (v2 > fastest * fastest) {
                fastest = std::sqrt(v2);
                at = a;
            }
        }
        if (solver.time() >= next || problem) {
            const auto layers = hydrostatic_layers<D>(p, dx, 1000 * 9.81, 0);
            const Real bottom = layers.front().expected;
            Real error = 0;
            for (const PressureLayer& layer : layers) {
                if (layer.expected > 0.5 * bottom) {
                    error = std::max(error, std::abs(layer.mean - layer.expected) / layer.expected);
                }
            }
            std::printf("t %.3f steps %llu dt %.3g vmax %.3g at x %.4f z %.4f err %.3f%%\n",
                        solver.time(), static_cast<unsigned long long>(solver.steps()), solver.dt(),
                        fastest, p.x[0][at], p.x[D - 1][at], 100 * error);
            next += 0.1;
        }
        if (problem) {
            std::printf("UNSTABLE: %s\n", problem->detail.c_str());
            return 1;
        }
    }
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    if (argc < 7) {
        std::fprintf(stderr, "usage: settle_column D dx rows t_end width dt [cubic|wendland] "
                             "[plain|incremental]\n");
        return 2;
    }
    const int dimension = std::atoi(argv[1]);
    const Real dx = std::atof(argv[2]), t_end = std::atof(argv[4]), width = std::atof(argv[5]);
    const int rows = std::atoi(argv[3]);
    const Real dt = std::atof(argv[6]);
    const bool wendland = argc > 7 && std::string(argv[7]) == "wendland";
    const bool incremental = argc > 8 && std::string(argv[8]) == "incremental";
    return dimension == 2 ? settle<2>(dx, rows, t_end, width, dt, wendland, incremental)
                          : settle<3>(dx, rows, t_end, width, dt, wendland, incremental);
}
