#pragma once
// Settings the solver tests share.
#include "solver/solver_settings.hpp"

namespace ecc::test {

// Water-like Newtonian settings at spacing dx (h/dx as model.md section 3).
inline SolverSettings water(int dimension, Real dx) {
    SolverSettings s;
    s.dimension = dimension;
    s.dx = dx;
    s.h = (dimension == 2 ? 1.3 : 1.5) * dx;
    s.rheology = RheologyModel::newtonian;
    s.material.density = 1000;
    s.material.plastic_viscosity = 1e-3;
    s.artificial_viscosity = 0.1;
    s.wall_viscosity = 1e-6;
    return s;
}

} // namespace ecc::test
