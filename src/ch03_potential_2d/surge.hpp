// ch03_potential_2d/surge.hpp — Report 815 ch.3.1: sectional surge added mass and damping.
//
// Default method [R815 ch.3.1]: the total surge added mass of Sargent & Kaplan (1974) — Lamb's
// longitudinal added-mass factor of the prolate spheroid with the ship's L/B — distributed over
// the length in proportion to |dA_s/dx|, and the thin-ship potential surge damping of Kaplan &
// Jacobs (1960) for the Haskind-equivalent section y_b(z) = (B_s/2)(1 - (|z|/D_s)^N),
// N = sigma_s/(1 - sigma_s).
// Alternative [R815 ch.3.1] (SURGE_METHOD LONGITUDINAL_LEWIS): the ship's longitudinal
// "section" (breadth L_pp, draught T, area coefficient C_B) sways as a Lewis cylinder of ch.3.2;
// its M22*, N22* per unit breadth times B give the total M11, N11, distributed likewise.
//
// Inputs: station positions x, sectional areas A_s, breadths B_s, draughts D_s, area
// coefficients sigma_s, the total (L, B, volume), the frequency of oscillation omega.
// Outputs: M11'(x) [kg/m] and N11'(x) [kg/(m s)] at the stations.
// Assumptions / divergences:
//  * The end sections' areas are jumps of A_s (transom, full-ended barge): |dA_s/dx| has deltas of
//    weight A_s(x_A), A_s(x_F) at the ends, lumped on the end stations as A_end / W_end (W_end the
//    station's weight in ch02::integrate_along_length); the smooth part is normalised by its
//    trapezoid integral plus the end areas (issue 16 item 2). The Kaplan-Jacobs damping gets the
//    end faces as 2-D piston wavemakers (Havelock 1929), lumped the same way.
//  * dA_s/dx and dB_s/dx are taken from the quadratic through each station and its neighbours
//    (one-sided at the ends), the rule ch02 uses to integrate along the length.
//  * sigma_s >= 0.98 is treated as N = 49 (almost rectangular); deep water, zero speed.
#pragma once

#include <vector>

namespace seastrip::ch03 {

/// Lamb's longitudinal added-mass factor alpha = beta/(2 - beta) of a prolate spheroid with
/// the given length/breadth ratio (Sargent & Kaplan 1974) [R815 ch.3.1]. L > B > 0.
double surge_added_mass_factor(double length, double breadth);

/// Derivative df/dx at every station from the quadratic through neighbouring stations.
std::vector<double> station_derivative(const std::vector<double>& x, const std::vector<double>& f);

/// M11'(x_i) = alpha rho nabla |dA_s/dx|_i / int |dA_s/dx| dx  [kg/m] [R815 ch.3.1].
std::vector<double> surge_added_mass(const std::vector<double>& x, const std::vector<double>& area, double length,
                                     double breadth, double volume, double rho);

/// N11'(x_i) = rho omega (dB_s/dx)^2 [ int_{-D_s}^0 (1 - (|z|/D_s)^N) e^{k z} dz ]^2, k = omega^2/g
/// [kg/(m s)] (Kaplan & Jacobs 1960; R815 ch.3.1).
std::vector<double> surge_damping(const std::vector<double>& x, const std::vector<double>& breadth,
                                  const std::vector<double>& draught, const std::vector<double>& sigma, double omega,
                                  double rho, double g);

/// Weights |dA_s/dx|_i / int |dA_s/dx| dx of the surge distribution [1/m], the end areas counted as
/// jumps (zero only if every area is zero) [R815 ch.3.1].
std::vector<double> surge_distribution(const std::vector<double>& x, const std::vector<double>& area);

/// Total surge added mass and damping by the longitudinal Lewis section [R815 ch.3.1]:
/// M11 = B M22*(L_pp, T, C_B; omega), N11 = B N22*(...) [kg, kg/s].
struct SurgeTotals {
  double added_mass = 0.0;  ///< M11 [kg]
  double damping = 0.0;     ///< N11 [kg/s]
};
SurgeTotals surge_longitudinal_lewis(double lpp, double breadth, double draught, double cb, double omega, double rho,
                                     double g);

}  // namespace seastrip::ch03
