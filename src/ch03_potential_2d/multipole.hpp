// ch03_potential_2d/multipole.hpp — 2-D potential added mass and damping of a Lewis section,
// deep water, zero speed, by the Ursell–Tasai multipole method.
//
// Report 815 ch.3.2 (sway: Tasai 1961), 3.3 (heave: Ursell 1949, Tasai 1959), 3.4 (roll: Tasai
// 1961).  All coefficients are per unit length of the cylinder and are evaluated at the
// frequency of oscillation omega (the encounter frequency when the ship has speed).
//
// Axes of the RESULT: ship axes (y to port, z up, roll positive starboard-down), so the sway-roll
// couplings have the sign of the ship system (Tasai's system has y down: the couplings change
// sign, see the manual).  Roll and its couplings are about the point O of the section in the
// still-water line on the centre plane; ch05 transfers them to G.
#pragma once

#include <complex>
#include <vector>

#include "ch03_potential_2d/lewis.hpp"

namespace seastrip::ch03 {

/// Added mass, damping and radiated wave amplitude ratio of one mode.
struct ModeCoefficients {
  double added_mass = 0.0;            ///< M' [kg/m] (sway, heave), [kg m^2/m] roll
  double damping = 0.0;               ///< N' [kg/(m s)] (sway, heave), [kg m^2/(m s)] roll
  double wave_amplitude_ratio = 0.0;  ///< eta_a/s_a: far-field wave per motion amplitude [m/m], roll [m/rad]
};

/// How to truncate the multipole series and collocate the body condition.
struct MultipoleOptions {
  int n_multipoles = 0;   ///< 0: choose from xi (see multipole.cpp); else this many
  int n_collocation = 0;  ///< 0: choose from n_multipoles; else this many angles in (0, pi/2]
};

/// Result of one section at one frequency.
struct SectionHydrodynamics {
  double omega = 0.0;                 ///< frequency of oscillation [rad/s]
  double xi = 0.0;                    ///< xi_b = omega^2 B_s/(2 g) [-]
  ModeCoefficients sway;              ///< M22', N22'
  ModeCoefficients heave;             ///< M33', N33'
  ModeCoefficients roll;              ///< M44', N44' about O (waterline centre)
  double sway_roll_added_mass = 0.0;  ///< M42': roll moment about O per unit sway acceleration [kg m/m]
  double sway_roll_damping = 0.0;     ///< N42' [kg/s]
  double roll_sway_added_mass = 0.0;  ///< M24': sway force per unit roll acceleration [kg m/m]
  double roll_sway_damping = 0.0;     ///< N24' [kg/s]
  /// Quality of the least-squares fit of the body condition, largest over the three problems:
  /// RMS residual of the stream-function condition, relative to the RMS of the right-hand side.
  double fit_residual = 0.0;
  /// Largest |(M0 P0 - N0 Q0)/(pi^2/2) - 1| over the three problems (energy balance of the fit).
  double energy_error = 0.0;
  int n_multipoles = 0;               ///< multipoles actually used
  int n_panels = 0;                   ///< close-fit: body panels of the half contour actually used (0: multipoles)
  bool high_frequency_limit = false;  ///< close-fit: the infinite-frequency limit was used (close_fit.cpp)
};

/// The 2-D radiation potentials of a section on its contour (the wave-force method DIFFRACTION of
/// ch.6; Salvesen, Tuck & Faltinsen 1970), at quadrature nodes of the PORT half of the contour (keel
/// to waterline); sway and roll are antisymmetric, heave symmetric, so the starboard half follows.
/// Ship axes (y to port, z up from the still waterline), time factor e^{i omega t}; phi_j is the
/// complex amplitude of the potential per unit velocity amplitude of mode j (sway, heave [m^2/s per
/// m/s], roll about O [m^2/s per rad/s]); the pressure -i omega rho phi_j gives the radiation force
/// -(i omega M_jj' + N_jj'), so rho int phi_j n_j dl over the whole contour (n out of the body) is
/// -(M_jj' - i N_jj'/omega) [manual/theory/ch06_wave_loads.md §6.5].
struct ContourPotentials {
  std::vector<double> y, z;          ///< node positions [m] (port half)
  std::vector<double> ny_dl, nz_dl;  ///< outward normal components times the node's arc-length weight [m]
  std::vector<std::complex<double>> sway, heave, roll;  ///< phi_2, phi_3, phi_4 at the nodes
  [[nodiscard]] std::size_t size() const { return y.size(); }
};

/// Nodes of the multipole contour potentials: Gauss-Legendre in the mapping angle theta (0, pi/2).
constexpr int n_potential_nodes = 32;

/// The nodes (y, z, n dl) of a Lewis form's contour potentials, potentials zero (degenerate: empty).
ContourPotentials lewis_potential_nodes(const LewisForm& form);

/// Solve sway, heave and roll of one Lewis section at one frequency.
/// Degenerate sections return zeros. omega must be > 0; tiny omega is clamped to xi_b >= 1e-6
/// (the heave added mass grows like ln xi_b as xi_b -> 0).
/// potentials (optional): the radiation potentials of the same solution on the contour, the
/// multipole series evaluated at lewis_potential_nodes() (Ursell 1949; Tasai 1959, 1961).
SectionHydrodynamics solve_section(const LewisForm& form, double omega, double rho, double g,
                                   const MultipoleOptions& options = {}, ContourPotentials* potentials = nullptr);

/// Infinite-frequency heave added mass of a Lewis form [kg/m] (Lewis 1929):
///   M33'(inf) = (rho pi B_s^2/8) [(1 + a1)^2 + 3 a3^2]/(1 + a1 + a3)^2.
double heave_added_mass_infinite_frequency(const LewisForm& form, double rho);

}  // namespace seastrip::ch03
