// bingham-poiseuille-2d (cases/channel_flows.cpp) with the explicit and the implicit viscous
// step, both in the pair form (model.md section 6: explicit and implicit compared like with
// like), at H = 10 dx: the explicit step's limit alpha_2 rho dx^2 / max mu_eff, with the
// plug near mu_0 = 1000 mu_B, needs ~1.4e5 steps there (~1e6 at the default H = 20 dx).
// The two profiles at t_end (profile.csv; the centre speed has settled to within 2 % from
// t = 0.12 s on) must agree within 2 % (L2), as the issue asks; measured 6e-6: both steps
// have the same steady state, and with the density filter off (the case's default) nothing
// in either depends on the number of steps. About a minute (label validation).
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "engine_run_support.hpp"

namespace ecc {
namespace {

// The u_m_s column of a run's profile.csv (z_m, u_m_s, u_exact_m_s, shear_rate_1_s).
std::vector<double> profile_velocities(const std::filesystem::path& run) {
    std::ifstream in(run / "profile.csv");
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line, "z_m,u_m_s,u_exact_m_s,shear_rate_1_s");
    std::vector<double> u;
    while (std::getline(in, line)) {
        std::istringstream row(line);
        std::string z, velocity;
        std::getline(row, z, ',');
        std::getline(row, velocity, ',');
        u.push_back(std::stod(velocity));
    }
    return u;
}

TEST(BinghamChannel, ExplicitAndImplicitSteadyProfilesAgree) {
    const test::TempDir dir;
    const std::string common = "--case bingham-poiseuille-2d --set dx=0.002 --set "
                               "viscous_form=pair --threads 2";
    std::vector<std::vector<double>> profiles;
    for (const std::string solver : {"explicit", "implicit"}) {
        const auto run = dir / solver;
        const test::Command c =
            test::run_engine(dir, fmt::format("{} --set viscosity_solver={} --out '{}'", common,
                                              solver, run.string()));
        ASSERT_EQ(c.exit_status, 0) << c.err;
        ASSERT_EQ(test::read_summary(run)["status"], "ok");
        profiles.push_back(profile_velocities(run));
    }
    ASSERT_EQ(profiles[0].size(), 10U);
    ASSERT_EQ(profiles[1].size(), profiles[0].size());
    double difference = 0, norm = 0;
    for (std::size_t j = 0; j < profiles[0].size(); ++j) {
        difference += std::pow(profiles[0][j] - profiles[1][j], 2);
        norm += profiles[1][j] * profiles[1][j];
    }
    EXPECT_LT(std::sqrt(difference / norm), 0.02);
}

} // namespace
} // namespace ecc
