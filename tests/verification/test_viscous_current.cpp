// A viscous gravity current against its exact late-time law (Huppert 1982, J. Fluid Mech.
// 121, 43-58): a Newtonian fluid of area A (per unit width, each side of the symmetry
// plane) spreading on a rigid no-slip plate in 2D has, once it is long and thin, its front
// at
//
//   x_N(t) = 1.411 (g A^3 (t - t_0) / (3 nu))^(1/5),
//
// so x_N^5 grows at the constant rate 1.411^5 g A^3 / (3 nu), whatever the release (t_0,
// the virtual origin, is set by the early, non-lubrication collapse). The case: `slump-2d`
// (the 100/200/300 mm cone) filled with a Newtonian fluid, mu = 200 Pa s, no fibres, the
// cone lifted 1 mm at 1 m/s and removed; by t = 5 s the heap is 6 cm high and 80 cm long
// (aspect ratio 0.13, Reynolds number 0.01: the lubrication limit, whose neglected terms
// are O(aspect^2), 2 %). The rate is fitted to x_N^5 over t = 5-10 s (51 monitor rows);
// A is the fill's (mortar particles x dx^2 / 2).
//
// The implicit pressure step with the incremental splitting, dx = 8 mm (6 spacings of
// depth), is held to 10 % of the law: measured 0.980 of it (0.964 before the dummies pressed
// a particle nearer than dx / 2, WallCompression; then 0.996 at dx = 4 mm). The 10 %
// is the front's discreteness (x_N moves in steps of a few mm, 5x that in x_N^5) and the
// thin layer's resolution, which at 8 mm the rate still shows. The weakly compressible
// step is not held to it here: it converges more slowly, 1.19 / 1.10 / 0.98 of the law at
// dx = 8 / 4 / 2 mm (perf/incompressible/README.md, "A yardstick").
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "cases/case_run_support.hpp"
#include "engine_run_support.hpp"

namespace ecc {
namespace {

TEST(ViscousCurrent, ImplicitStepFollowsHuppertsLateTimeLaw) {
    const test::TempDir dir;
    const auto out = dir / "run";
    const double dx = 0.008, mu = 200, rho = 2065, g = 9.81;
    const test::Command c = test::run_engine(
        dir, fmt::format("--case slump-2d --set dx={} --set t_end=10 --set rheology=newtonian"
                         " --set mu_B={} --set rho0={} --set fibre_count=0"
                         " --set cone_lift_speed=1 --set cone_lift_clearance=0.001"
                         " --set pressure_solver=implicit --set pressure_splitting=incremental"
                         " --threads 1 --out '{}'",
                         dx, mu, rho, out.string()));
    ASSERT_EQ(c.exit_status, 0) << c.err;
    const nlohmann::json summary = test::read_summary(out);
    ASSERT_EQ(summary["status"], "ok");
    const double area = summary["particles"]["mortar"].get<double>() * dx * dx / 2;

    // Least squares of x_N^5 against t over 5-10 s.
    const auto monitors = test::read_monitors(out / "monitors.csv");
    const std::vector<double>& time = monitors.at("time_s");
    const std::vector<double>& spread = monitors.at("spread_m");
    double n = 0, st = 0, sy = 0, stt = 0, sty = 0;
    for (std::size_t i = 0; i < time.size(); ++i) {
        if (time[i] < 5 - 1e-6) {
            continue;
        }
        const double y = std::pow(spread[i] / 2, 5);
        n += 1;
        st += time[i];
        sy += y;
        stt += time[i] * time[i];
        sty += time[i] * y;
    }
    ASSERT_GE(n, 40) << "monitor rows from t = 5 s on";
    const double rate = (n * sty - st * sy) / (n * stt - st * st);
    const double law = std::pow(1.411, 5) * g * std::pow(area, 3) / (3 * mu / rho);
    EXPECT_NEAR(rate / law, 1, 0.1) << "x_N^5 grows at " << rate << " m^5/s, the law " << law;
}

} // namespace
} // namespace ecc
