// ch03_potential_2d/damping_check.hpp — the sign of the 2-D diagonal radiation damping [R815 ch.3.2].
#pragma once

#include "ch03_potential_2d/multipole.hpp"

namespace seastrip::ch03 {

/// Relative tolerance of check_radiation_damping: a diagonal damping N_kk' below
/// -tolerance x (omega |M_kk'| + |N_kk'|) is a failure. omega M + i N (times omega) is the one
/// complex radiation coefficient both solvers compute, so its round-off is relative to that
/// magnitude; 1e-6 is the energy-balance target of the multipole solver (multipole.cpp,
/// adapt_tolerance), far above double round-off (1e-16 times the condition of the solves) and far
/// below any physical damping.
inline constexpr double negative_damping_tolerance = 1e-6;

/// Radiation damping is energy leaving the section in the waves it makes: at zero speed (the 2-D
/// problem has none) the diagonal terms are N_kk' = rho g^2 (eta_k/s_k)^2 / omega^3 >= 0 [R815
/// ch.3.2, after Ursell (1949) and Tasai (1959)]. A sway, heave or roll damping that is negative
/// beyond negative_damping_tolerance is a physically impossible coefficient: a CalcError naming
/// ch.3, the section (1-based number) and omega, so that it is never printed or used (guards issue 22).
void check_radiation_damping(const SectionHydrodynamics& h, int section, double omega);

}  // namespace seastrip::ch03
