// ch04_viscous_damping/ch04_viscous_damping.hpp — Report 815 ch.4: viscous corrections to the
// potential damping in surge and roll.
//
// Report chapter/sections: 4.1 (viscous surge damping from a still-water resistance curve),
// 4.2 (roll damping: free-rolling analysis, Ikeda-Himeno-Tanaka component method).
// What:
//  * Roll (4.2): equivalent linear roll damping about the roll axis through G, per speed, frequency
//    of oscillation and roll amplitude, component by component after Ikeda, Himeno & Tanaka (1978):
//    friction (Kato 1958, speed correction of Tamiya as given by Ikeda), eddy making (Ikeda 1978,
//    speed reduction of Ikeda et al. 1978), hull lift (Ikeda et al. 1978 after Yumuro), wave (the
//    ch.3 strip integral of N44' transferred to G, with Ikeda's speed correction), bilge keels
//    (Ikeda, Komatsu, Himeno & Tanaka 1979: normal force and hull pressure). Or, on the decay route,
//    b44 = b1 + (8/(3 pi)) omega phi_a b2 from extinction coefficients kappa(phi) of a free-rolling test,
//    of which ch.7 adds the excess over ch.5's own potential b44(V, omega0) (so that ch.7's total at
//    omega0 is the test's at every speed).
//  * Surge (4.1): N11,visc = dR/dV of a resistance curve (user curve or ITTC-1957 line with a form
//    factor), and its pitch coupling through the lever z_R - z_G.
// Inputs: ch02::Ship, the Lewis forms of ch03 (eddy making), ch03's 2-D table (wave part, a44),
//   Options (bilge keels, decay data, resistance curve, roll amplitude, viscosity) made by the pipeline.
// Outputs: ViscousDamping (per speed: surge terms; a table of roll components at a compact frequency
//   set around the roll natural frequency), and the function roll_damping() for ch.7's iteration.
// Validity: Ikeda's empirical formulas were fitted for conventional ships, 0 <= Fn <~ 0.3,
//   sections with sigma_s < 0.99, G near the waterline (|OG|/d < ~0.5). Bilge keels at the bilge.
// Divergences and choices (manual/ch04_viscous_damping.md):
//  * Kato's Reynolds number is Re = 3.22 r_f^2 phi_a^2/(T nu) with the PERIOD T = 2 pi/omega; quoted
//    with omega instead of 1/T it is wrong by 2 pi (the form 0.787 rho S r^2 sqrt(omega nu)[1 +
//    0.00814 (...)^0.386] of Ikeda's paper fixes it). The turbulent term is 0.014 Re^-0.114.
//  * Lift slope k_N = 2 pi d/L + kappa (4.1 B/L - 0.045) (Ikeda's sign); kappa from Ikeda's C_M steps.
//  * Bilge keel normal force and hull pressure carry f^2 (the moment goes with (f r_b phi')^2).
//  * Hull pressure coefficient A = (m3 + m4) m8 - m7^2, B with m4^3 (rederived, see the manual).
//  * The wave part is REPORTED but ch.5 already has the potential roll damping: ch.7 must add
//    RollDampingComponents::viscous() only (friction + eddy + lift + bilge keels, or the decay excess).
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "ch02_ship/ch02_ship.hpp"
#include "ch03_potential_2d/ch03_potential_2d.hpp"
#include "ch04_viscous_damping/ikeda_components.hpp"
#include "core/diagnostics.hpp"

namespace seastrip::ch04 {

enum class RollDampingMethod {
  ikeda,  ///< Ikeda-Himeno-Tanaka components (default)
  decay,  ///< free-rolling test extinction coefficients
  none,   ///< potential damping only
};

/// A pair of bilge keels (port + starboard) [R815 ch.4.2; Ikeda et al. 1979].
struct BilgeKeel {
  double length = 0.0;    ///< length of one keel [m]
  double breadth = 0.0;   ///< breadth b_BK normal to the hull [m]
  double x_centre = 0.0;  ///< middle of the keel forward of the AP [m]
  std::string placed{};   ///< how x_centre was chosen, for the report (empty: given on the card)
  /// false: x_centre not given (BILGE_KEEL without x): roll_hull() centres the keel on the largest
  /// sections (default_keel_middle) and says so in `placed`
  bool x_given = true;
};

/// The default middle of a bilge keel: the middle of the largest sections [R815 ch.4.2; deck
/// BILGE_KEEL]. On a box, a barge or a hull with a parallel middle body several sections share the
/// largest area (equal within 1e-6 of it, the round-off of the section integration); the keel is
/// centred between the first and the last of them, i.e. on the parallel middle body, not at the
/// first one (which put it at x = 0 on a box and outside the stations: guards issue 27 item 1).
struct KeelMiddle {
  double x = 0.0;      ///< forward of the AP [m]
  std::string placed;  ///< how, for the report
};
KeelMiddle default_keel_middle(const ch02::Ship& ship);

/// Extinction curve of a free-rolling test at one speed [R815 ch.4.2.2].
struct DecayCurve {
  double speed_ms = 0.0;                          ///< [m/s]
  std::vector<std::pair<double, double>> points;  ///< (mean amplitude phi_bar [rad], kappa [-])
};

/// Least-squares line kappa = kappa1 + kappa2 phi_bar [R815 ch.4.2.2].
struct ExtinctionFit {
  double kappa1 = 0.0;  ///< [-]
  double kappa2 = 0.0;  ///< [1/rad]
};
ExtinctionFit fit_extinction(const std::vector<std::pair<double, double>>& points);

/// Non-linear damping b44(phi') = b1 phi' + b2 phi'|phi'| from an extinction line, for a roll
/// inertia (I_xx + a44) [kg m^2] and natural frequency omega0 [rad/s] [R815 ch.4.2.2, derived]:
/// b1 = 2 kappa1 (I + a) omega0, b2 = (3 pi/8) 2 kappa2 (I + a).
struct QuadraticRollDamping {
  double b1 = 0.0;  ///< linear [N m s/rad]
  double b2 = 0.0;  ///< quadratic [N m s^2/rad^2]
  /// Energy-equivalent linear coefficient at amplitude phi_a [rad], frequency omega [rad/s].
  [[nodiscard]] double equivalent(double omega, double phi_a) const;
};
QuadraticRollDamping decay_damping(const ExtinctionFit& fit, double inertia, double omega0);

/// Extinction coefficients from the successive extremes of a decay record (alternating signs,
/// every half period): (phi_bar_i = (|phi_i| + |phi_i+1|)/2, kappa_i = delta_i/sqrt(pi^2 + delta_i^2)),
/// delta_i = ln(|phi_i|/|phi_i+1|) [R815 ch.4.2.2].
std::vector<std::pair<double, double>> extinction_from_extremes(const std::vector<double>& extremes);

struct Options {
  RollDampingMethod method = RollDampingMethod::ikeda;  ///< with the roll held (FREE_MODES): none
  std::vector<BilgeKeel> bilge_keels;
  std::vector<DecayCurve> decay;                                 ///< in increasing speed
  double roll_amplitude = 5.0 * 3.14159265358979323846 / 180.0;  ///< linearisation amplitude [rad]
  double kinematic_viscosity = 1.1883e-6;                        ///< nu [m^2/s] (sea water, 15 deg C, ITTC 2011)
  std::vector<std::pair<double, double>> resistance;             ///< (V [m/s], R [N]); empty: ITTC-1957 line
  double form_factor = -1.0;  ///< k of the ITTC line; < 0: empirical estimate (see surge.cpp)
  /// Decay route: the potential roll damping b44(V, omega) about G that ch.5 gives and ch.7 adds the
  /// viscous part to [N m s/rad] (made by the pipeline from ch.5's own strip integration, speed and
  /// end terms included). Empty: the zero-speed ch.3 strip integral B_W(omega), which is ch.5's b44
  /// at V = 0 (and at every V with END_TERMS OFF) for the same section method.
  std::function<double(double speed, double omega)> potential_b44;
};

/// Geometry of the ship needed by the roll damping, computed once from the ship and its Lewis forms.
struct RollHull {
  Fluid fluid;
  double lpp = 0.0, breadth = 0.0, draught = 0.0;  ///< [m]
  double cb = 0.0, cm = 0.0;                       ///< block and midship coefficients [-]
  double og = 0.0;                                 ///< OG: G below the still-water line, T - KG [m] (positive down)
  double wetted_surface = 0.0;                     ///< S_f from the section girths [m^2]
  double z_wetted_centroid = 0.0;                  ///< centroid of the wetted surface above the base line [m]
  double inertia_xx = 0.0;                         ///< I_xx = m k_xx^2 [kg m^2]
  double c44 = 0.0;                                ///< rho g nabla GM_T [N m/rad]
  double volume = 0.0;                             ///< nabla [m^3]
  std::vector<double> x;                           ///< section positions [m]
  std::vector<EddySection> eddy;                   ///< per section (degenerate: draught 0)
  std::vector<double> eddy_cr;                     ///< Ikeda's C_R per section (eddy_coefficient at og), computed once
  std::vector<double> bilge_radius;                ///< R_b per section [m] (see bilge_radius_from_offsets)
  std::vector<double> bilge_radius_area;  ///< Ikeda's R_b(sigma) per section, for comparison [m] (bilge_radius_from_area)
  double friction_radius = 0.0;           ///< Kato's friction radius r_f (friction_radius at og) [m]
  double lift_slope = 0.0;                ///< k_N of the lift damping (lift_slope of L, B, T, C_M) [-]
  /// ch.3's 2-D table of the run (the wave part and the roll added inertia read it); shared, so
  /// that a ViscousDamping stays usable after the run returns. nullptr: ROLL_DAMPING NONE.
  std::shared_ptr<const ch03::SectionTable> table;
  std::vector<BilgeKeel> bilge_keels;
};

/// Bilge radius of a section from its offsets: the wet contour meets the 45-degree line from the
/// corner (B_s/2, keel) at distance delta; a quarter circle tangent to bottom and side has
/// delta = R (sqrt 2 - 1). Limited to min(D_s, B_s/2).
double bilge_radius_from_offsets(const ch02::Section& s);
/// Ikeda's estimate from the area coefficient, R_b = 2 d sqrt(H0 (sigma - 1)/(pi - 4)), same limits
/// (exact for a rectangle with quarter-circle bilges; for comparison and tests).
double bilge_radius_from_area(double draught, double h0, double sigma);

RollHull roll_hull(const ch02::Ship& ship, const std::vector<ch03::LewisForm>& lewis,
                   std::shared_ptr<const ch03::SectionTable> table, const Options& options, Diagnostics& diag);

/// The frequencies of oscillation ch.4 reads ch.3's table at [rad/s]: the roll natural frequency
/// omega0 and the table omega0 x (0.5 .. 1.5), bounded by the dry frequency omega_d = sqrt(c44/I_xx)
/// (a44 >= 0, so omega0 <= omega_d): [0.25, 1.5] omega_d, which holds omega0 x 0.5 for a44 up to
/// 3 I_xx (beyond it viscous_damping throws). Empty with ROLL_DAMPING NONE or without GM_T > 0.
ch03::FrequencyRange frequency_range(const ch02::Ship& ship, const Options& options);

/// Equivalent linear roll damping about G, component by component [N m s/rad].
struct RollDampingComponents {
  double friction = 0.0;           ///< B_F
  double eddy = 0.0;               ///< B_E
  double lift = 0.0;               ///< B_L
  double wave = 0.0;               ///< B_W (potential, reported only; ch.5 has it)
  double bilge_keel_normal = 0.0;  ///< B_BKN
  double bilge_keel_hull = 0.0;    ///< B_BKH
  double decay_excess = 0.0;       ///< decay route: b44,eq(test) - b44_ch5(V, omega0); 0 otherwise
  double total = 0.0;              ///< sum of all the above
  [[nodiscard]] double bilge_keel() const { return bilge_keel_normal + bilge_keel_hull; }
  /// What ch.7 adds to the potential b44 of ch.5.
  [[nodiscard]] double viscous() const { return total - wave; }
};

/// Potential roll damping and added inertia of the whole ship about G at omega, zero speed, from
/// ch.3's table (hull.table) [R815 ch.3.4, transfer to G as ch.5].
struct RollPotential {
  double b44 = 0.0;  ///< [N m s/rad]
  double a44 = 0.0;  ///< [kg m^2]
};
RollPotential roll_potential(const RollHull& hull, double omega);

/// Ikeda components at speed V [m/s], frequency of oscillation omega [rad/s] (encounter) and roll
/// amplitude phi_a [rad]. The wave part reads ch.3's table; pass a known zero-speed value in
/// wave_zero_speed (>= 0) to skip it (ch.7's amplitude iteration).
RollDampingComponents ikeda_roll_damping(const RollHull& hull, double speed, double omega, double phi_a,
                                         double wave_zero_speed = -1.0);

/// Natural roll frequency omega0 = sqrt(c44/(I_xx + a44(omega0))), by the secant method.
double roll_natural_frequency(const RollHull& hull);

/// Viscous surge damping at one speed [R815 ch.4.1].
struct SurgeDamping {
  double speed_ms = 0.0;
  double resistance = 0.0;  ///< R(V) [N]
  double n11 = 0.0;         ///< N11,visc = dR/dV [N s/m]
  double lever = 0.0;       ///< z_R - z_G (z_R: centroid of the wetted surface) [m]
  double n15 = 0.0;         ///< = N51 = lever N11 [N s]
  double n55 = 0.0;         ///< lever^2 N11 [N m s]
};

/// Resistance and its slope at V from a curve (quadratic through the 3 nearest points, (0,0) added).
std::pair<double, double> resistance_and_slope(const std::vector<std::pair<double, double>>& curve, double speed);
/// ITTC-1957 line R = 1/2 rho S V^2 (1 + k) C_F and its exact derivative.
std::pair<double, double> ittc57_resistance_and_slope(const Fluid& fluid, double wetted_surface, double lpp,
                                                      double form_factor, double speed);
/// Empirical form factor estimate (see surge.cpp).
double empirical_form_factor(double cb, double lpp, double breadth, double draught);

SurgeDamping surge_damping(const RollHull& hull, const Options& options, double zg_above_base, double speed);

/// One row of the roll damping table.
struct RollDampingPoint {
  double speed_ms = 0.0;
  double omega = 0.0;           ///< frequency of oscillation [rad/s]
  double roll_amplitude = 0.0;  ///< [rad]
  RollDampingComponents b;
  double critical = 0.0;  ///< 2 sqrt((I_xx + a44(omega)) c44) [N m s/rad]
};

/// The result of ch.4 for the run.
struct ViscousDamping {
  RollDampingMethod method = RollDampingMethod::ikeda;
  double roll_amplitude = 0.0;  ///< linearisation amplitude of the run [rad]
  double omega0 = 0.0;          ///< natural roll frequency (zero speed) [rad/s]
  RollHull hull;
  std::vector<DecayCurve> decay;                     ///< decay route: the test curves
  std::vector<QuadraticRollDamping> decay_by_speed;  ///< decay route: b1, b2 per run speed
  double inertia0 = 0.0;                             ///< I_xx + a44(omega0) [kg m^2]
  double wave_omega0 = 0.0;  ///< zero-speed potential B_W at omega0 (ch.3 strip integral) [N m s/rad]
  /// decay route: ch.5's potential b44(V, omega0) per run speed (Options::potential_b44), the part of
  /// the test's damping that ch.7 already has from ch.5 [N m s/rad]
  std::vector<double> potential_omega0;
  std::vector<double> speeds;           ///< run speeds [m/s]
  std::vector<double> omegas;           ///< table frequencies [rad/s]
  std::vector<double> amplitudes;       ///< table amplitudes [rad]
  std::vector<RollDampingPoint> table;  ///< speed-major, then omega, then amplitude
  std::vector<SurgeDamping> surge;      ///< per run speed
  [[nodiscard]] const RollDampingPoint& at(std::size_t speed_i, std::size_t omega_i, std::size_t amp_i) const {
    return table[(speed_i * omegas.size() + omega_i) * amplitudes.size() + amp_i];
  }
};

/// Roll damping of the selected method at (speed, omega, phi_a), all components including the wave
/// part (ch.3's table). Decay curves are interpolated in speed.
RollDampingComponents roll_damping(const ViscousDamping& v, double speed, double omega, double phi_a);

/// Only what is added to the potential b44 of ch.5 [N m s/rad]: friction + eddy + lift + bilge keels
/// (IKEDA), b44,eq(test)(omega, phi_a) - b44_ch5(V, omega0) (DECAY; the ch.5 value interpolated
/// linearly between the run speeds), 0 (NONE). No multipole solve: cheap enough for ch.7's
/// iteration on the roll amplitude at every (speed, heading, frequency).
double viscous_roll_damping(const ViscousDamping& v, double speed, double omega, double phi_a);

/// ch.4 for the run: surge terms per speed and the roll table at omega0 x {0.5, 0.75, 1, 1.25, 1.5}
/// and amplitudes {2, 5, 10, 15 deg} plus the ROLL_AMPLITUDE, the 2-D values read from ch.3's table
/// (which must cover frequency_range()). With ROLL_DAMPING NONE only the surge terms (no omega0, no
/// roll table: nothing of ch.3 is read).
ViscousDamping viscous_damping(const ch02::Ship& ship, const std::vector<ch03::LewisForm>& lewis,
                               std::shared_ptr<const ch03::SectionTable> table, const SpeedGrid& speeds,
                               const Options& options, Diagnostics& diag);

}  // namespace seastrip::ch04
