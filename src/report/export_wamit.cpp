// report/export_wamit.cpp — WAMIT-style numeric files and the RAO export table.
#include "report/export_wamit.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstddef>
#include <limits>

#include <fmt/format.h>

#include "core/constants.hpp"
#include "core/dof.hpp"
#include "core/error.hpp"

namespace seastrip::report {

namespace {

constexpr std::size_t none = std::numeric_limits<std::size_t>::max();

std::size_t zero_speed(const Results& r) {
  for (std::size_t s = 0; s < r.rao.axes->n_speeds(); ++s)
    if (r.rao.axes->speeds_ms[s] == 0.0) return s;
  return none;
}

/// WAMIT E-format number, always separated from its neighbour by a blank.
std::string e(double v) {
  if (v == 0.0 || !std::isfinite(v)) v = 0.0;  // -0 written as 0
  return fmt::format(" {:13.6E}", v);
}

int rot(std::size_t i) { return i >= 3 ? 1 : 0; }

// One rule for round-off in every WAMIT file (issue 18 item 13): a value is written as 0 when its
// magnitude is <= 1e-10 of its scale, the scale being of the same kind (translation or rotation) so
// that it does not depend on ULEN:
//  - a 6x6 matrix entry M_ij (.1, .hst): sqrt(d_i d_j), d_i = |M_ii|, or the largest |M_kk| of the
//    same kind where M_ii is 0 (e.g. C11 = C22 = 0 in .hst: d = C33);
//  - a vector entry v_i (.3, .4): the largest |v_k| of the same kind at the same period and heading.
// 1e-10 is far below the 7 significant digits written and far above double round-off (1e-16).
constexpr double noise = 1e-10;

using M6 = Eigen::Matrix<double, 6, 6>;

M6 denoised(const M6& m) {
  double diag_max[2] = {0.0, 0.0};
  for (Eigen::Index i = 0; i < 6; ++i) diag_max[i >= 3] = std::max(diag_max[i >= 3], std::abs(m(i, i)));
  double d[6];
  for (Eigen::Index i = 0; i < 6; ++i) {
    const double own = std::abs(m(i, i));
    d[i] = own > noise * diag_max[i >= 3] ? own : diag_max[i >= 3];
  }
  M6 out = m;
  for (Eigen::Index i = 0; i < 6; ++i)
    for (Eigen::Index j = 0; j < 6; ++j)
      if (std::abs(m(i, j)) <= noise * std::sqrt(d[i] * d[j])) out(i, j) = 0.0;
  return out;
}

/// Rows "PER BETA I Mod Pha Re Im" of one complex vector per period and heading.
void complex_rows(std::string& out, double per, double beta_deg, const std::complex<double>* v, const double* scale) {
  double largest[2] = {0.0, 0.0};
  for (std::size_t i = 0; i < 6; ++i) largest[i >= 3] = std::max(largest[i >= 3], std::abs(v[i] / scale[i]));
  for (std::size_t i = 0; i < 6; ++i) {
    std::complex<double> x = v[i] / scale[i];
    if (std::abs(x) <= noise * largest[i >= 3]) x = 0.0;  // round-off of a mode that is zero by symmetry
    const double mod = std::abs(x);
    const double pha = mod > 0.0 ? rad_to_deg(std::arg(x)) : 0.0;
    out += e(per) + e(beta_deg) + fmt::format(" {:5d}", i + 1) + e(mod) + e(pha) + e(x.real()) + e(x.imag()) + "\n";
  }
}

}  // namespace

std::string wamit_export_problem(const deck::Deck& deck) {
  if (!deck.speeds.given) return {};  // default speed 0
  for (double v : deck.speeds.value)
    if (v == 0.0) return {};
  return "--export wamit needs the zero-speed results (WAMIT's formats have no forward speed), but the deck's "
         "SPEEDS card has no 0; add 0 to SPEEDS";
}

std::vector<OutputFile> render_wamit(const Results& r, const std::string& deck_name, const WamitOptions& options) {
  const std::size_t s0 = zero_speed(r);
  if (s0 == none)
    throw UsageError(
        "--export wamit: the run has no zero speed (WAMIT's formats have no forward speed); add 0 to "
        "SPEEDS");
  const double rho = r.ship.rho, g = r.ship.g, L = options.ulen;
  const auto& rao = r.rao;
  const auto& cf = r.coefficients;
  const auto& wl = r.wave_loads;
  auto scaled = [&](const M6& m, int base, double extra) {  // M_ij / (extra L^(base + rot i + rot j))
    M6 out;
    for (std::size_t i = 0; i < 6; ++i)
      for (std::size_t j = 0; j < 6; ++j)
        out(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = m(static_cast<Eigen::Index>(i),
                                                                            static_cast<Eigen::Index>(j)) /
                                                                          (extra * std::pow(L, base + rot(i) + rot(j)));
    return out;
  };

  std::string f1;
  // PER = 0: the infinite-frequency limit (WAMIT: PER = 0 is zero period, omega -> infinity; PER = -1
  // would be zero frequency, which does not exist in 2-D strip theory: M33' ~ ln omega). Only the
  // entries ch.5 knows (surge, heave, pitch; ch05::infinite_frequency_added_mass); "PER I J Abar".
  {
    const M6 a = denoised(scaled(cf.added_mass_infinite, 3, rho));
    for (Eigen::Index i = 0; i < 6; ++i)
      for (Eigen::Index j = 0; j < 6; ++j)
        if (cf.added_mass_infinite_known(i, j))
          f1 += e(0.0) + fmt::format(" {:5d} {:5d}", i + 1, j + 1) + e(a(i, j)) + "\n";
  }
  for (std::size_t w = 0; w < rao.axes->n_frequencies(); ++w) {
    const double om = rao.axes->omegas[w];
    const double per = 2.0 * pi / om;
    const auto& c = cf.at(s0, 0, w);
    const M6 a = denoised(scaled(c.A, 3, rho)), b = denoised(scaled(c.B, 3, rho * om));
    for (Eigen::Index i = 0; i < 6; ++i)
      for (Eigen::Index j = 0; j < 6; ++j)
        f1 += e(per) + fmt::format(" {:5d} {:5d}", i + 1, j + 1) + e(a(i, j)) + e(b(i, j)) + "\n";
  }

  std::string f3, f4;
  double force_scale[6], motion_scale[6];
  for (std::size_t i = 0; i < 6; ++i) {
    force_scale[i] = rho * g * 1.0 * std::pow(L, 2 + rot(i));  // A = 1 m
    motion_scale[i] = 1.0 / std::pow(L, rot(i));               // A / ULEN^n
  }
  for (std::size_t w = 0; w < rao.axes->n_frequencies(); ++w) {
    const double per = 2.0 * pi / rao.axes->omegas[w];
    for (std::size_t h = 0; h < rao.axes->n_headings(); ++h) {
      const double beta = rad_to_deg(rao.axes->headings_rad[h]);
      complex_rows(f3, per, beta, wl.at(s0, h, w).data(), force_scale);
      complex_rows(f4, per, beta, rao.at(s0, h, w).data(), motion_scale);
    }
  }

  std::string hst;
  const M6 C = denoised(scaled(cf.values[s0].front().C, 2, rho * g));
  for (Eigen::Index i = 0; i < 6; ++i)
    for (Eigen::Index j = 0; j < 6; ++j) hst += fmt::format(" {:5d} {:5d}", i + 1, j + 1) + e(C(i, j)) + "\n";

  // The constants a reader needs to re-dimensionalise (rho, g, ULEN, depth) and the body's mass
  // (issue 18 item 13): a force control file in WAMIT's alternative form 2 (header, option line,
  // RHO, XCG YCG ZCG, IMASS + the 6x6 mass matrix, IDAMP, ISTIF, NBETAH, NFIELD), dimensional, in the
  // body system (origin at G, so the centre of gravity is 0 0 0) ...
  const M6 mass = denoised(r.ship.loading.mass_matrix);
  auto matrix_lines = [](const M6& m) {
    std::string out;
    for (Eigen::Index i = 0; i < 6; ++i) {
      for (Eigen::Index j = 0; j < 6; ++j) out += e(m(i, j));
      out += "\n";
    }
    return out;
  };
  const std::string where = fmt::format("origin at G: x = {} m forward of the AP, y = 0, z = {} m above the base line",
                                        csv_number(r.ship.loading.xg), csv_number(r.ship.loading.kg));
  std::string frc = fmt::format("seastrip {} {}: force control file, alternative form 2; {}\n", SEASTRIP_VERSION,
                                deck_name, where);
  frc += " 1 0 1 1 0 0 0 0 0      IOPTN(1-9): added mass and damping, diffraction exciting forces, motions\n";
  frc += fmt::format("{}      RHO [kg/m^3]\n", e(rho));
  frc += fmt::format("{}{}{}      XCG YCG ZCG [m], body system\n", e(0.0), e(0.0), e(0.0));
  frc += " 1      IMASS: the mass matrix about G [kg, kg m^2] follows\n" + matrix_lines(mass);
  frc += " 0      IDAMP\n 0      ISTIF\n 0      NBETAH\n 0      NFIELD\n";
  // ... a potential control file (.pot: header, HBOT, IRAD IDIFF, NPER, PER, NBETA, BETA, NBODY, GDF,
  // XBODY, IMODE) for the water depth (HBOT; -1 = infinite), the periods and the headings ...
  std::string pot = fmt::format(
      "seastrip {} {}: potential control file (water depth, periods, headings of the "
      "export; there is no panel geometry)\n",
      SEASTRIP_VERSION, deck_name);
  pot += fmt::format("{}      HBOT [m] (-1: infinite depth)\n",
                     e(std::isfinite(r.conditions.water_depth) ? r.conditions.water_depth : -1.0));
  pot += " 1 1      IRAD IDIFF\n";
  pot += fmt::format(" {}      NPER\n", rao.axes->n_frequencies());
  for (std::size_t w = 0; w < rao.axes->n_frequencies(); ++w) pot += e(2.0 * pi / rao.axes->omegas[w]);
  pot += fmt::format("\n {}      NBETA\n", rao.axes->n_headings());
  for (std::size_t h = 0; h < rao.axes->n_headings(); ++h) pot += e(rad_to_deg(rao.axes->headings_rad[h]));
  pot += fmt::format(
      "\n 1      NBODY\n {}.gdf\n{}{}{}{}      XBODY (body origin G in the global system)\n"
      " 1 1 1 1 1 1      IMODE\n",
      deck_name, e(0.0), e(0.0), e(0.0), e(0.0));
  // ... and a mass matrix file (.mmx layout: "Gravity: g Length scale: ULEN", the body's centre of
  // gravity and volume, then "I J M_ij C_ij D_ij" with IALTFRC = 2: dimensional mass, no external
  // stiffness or damping).
  std::string mmx = fmt::format(" seastrip {} {}: mass matrix file; {}\n\n", SEASTRIP_VERSION, deck_name, where);
  mmx += fmt::format(" Gravity:   {:.6f}   Length scale:   {:.6f}\n", g, L);
  mmx += " NBODY =  1   IALTFRC =  2\n\n WAMIT Outputs for body number =  1\n";
  const double vol = r.ship.hydrostatics.volume;
  mmx += fmt::format(" Volumes (VOLX,VOLY,VOLZ):  {:.6E}  {:.6E}  {:.6E}\n", vol, vol, vol);
  mmx += fmt::format(" Center of Gravity  (Xg,Yg,Zg):  {:.6f}  {:.6f}  {:.6f}\n\n", 0.0, 0.0, 0.0);
  mmx += "    I     J   Mass [kg, kg m, kg m^2]   External stiffness   External damping\n";
  for (Eigen::Index i = 0; i < 6; ++i)
    for (Eigen::Index j = 0; j < 6; ++j)
      mmx += fmt::format(" {:5d} {:5d}", i + 1, j + 1) + e(mass(i, j)) + e(0.0) + e(0.0) + "\n";
  return {{deck_name + ".1", f1},    {deck_name + ".3", f3},    {deck_name + ".4", f4},   {deck_name + ".hst", hst},
          {deck_name + ".frc", frc}, {deck_name + ".pot", pot}, {deck_name + ".mmx", mmx}};
}

std::string rao_export_csv(const Results& r) {
  const auto& rao = r.rao;
  const auto& ship = r.ship;
  std::string out = fmt::format(
      "# seastrip RAO export (seastrip {}): motions of the ship per unit wave amplitude\n"
      "# ship: L_pp = {} m, B = {} m, T = {} m, rho = {} kg/m^3, g = {} m/s^2\n"
      "# reference point: the centre of gravity G, x = {} m forward of the AP, y = 0, z = {} m above the base "
      "line ({} m above the still-water line)\n"
      "# axes: x forward, y to port, z up (right-handed); rotations right-handed about them: roll positive "
      "starboard down, pitch positive bow down, yaw positive bow to port\n"
      "# heading_deg: angle from the ship's +x axis (its course) to the direction the waves TRAVEL, positive "
      "towards +y (port): 180 = head seas, 90 = waves from starboard travelling to port, 0 = following seas "
      "(WAMIT's beta is the same angle)\n"
      "# time dependence: x(t) = amplitude cos(omega_e t + phase_lead_deg) = Re{{(re + i im) e^(i omega_e t)}}; "
      "the phase is a LEAD relative to the wave elevation at G, zeta(t) = zeta_a cos(omega_e t); for a lag "
      "convention (e^(-i omega t)) use -phase and -im\n"
      "# omega_rad_s: wave frequency (earth-fixed), omega_e_rad_s: encounter frequency (signed; = omega at V = 0), "
      "period_s = 2 pi / omega (wave period)\n"
      "# units: amplitude, re, im in m/m for surge, sway, heave and rad/m for roll, pitch, yaw (amplitude_unit; as "
      "rao.csv and the WAMIT .4 file); amplitude_deg: the amplitude with rotations in deg/m (translations m/m)\n"
      "speed_ms,heading_deg,omega_rad_s,omega_e_rad_s,period_s,dof,amplitude,amplitude_unit,phase_lead_deg,re,im,"
      "amplitude_deg\n",
      SEASTRIP_VERSION, csv_number(ship.lpp), csv_number(ship.breadth), csv_number(ship.draught), csv_number(ship.rho),
      csv_number(ship.g), csv_number(ship.loading.xg), csv_number(ship.loading.kg),
      csv_number(ship.loading.kg - ship.draught));
  for (std::size_t s = 0; s < rao.axes->n_speeds(); ++s)
    for (std::size_t h = 0; h < rao.axes->n_headings(); ++h)
      for (std::size_t w = 0; w < rao.axes->n_frequencies(); ++w) {
        const auto& m = rao.at(s, h, w);
        const double k = rao.axes->wave_numbers[w];
        for (Dof d : all_dofs) {
          const bool r_ = is_rotation(d);
          const double scale = r_ ? k : 1.0;
          const double amp = printed_amplitude(m(idx(d)), scale);
          const std::complex<double> v = amp > 0.0 ? m(idx(d)) : std::complex<double>{};
          out += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{}\n", csv_number(rao.axes->speeds_ms[s]),
                             csv_number(rad_to_deg(rao.axes->headings_rad[h])), csv_number(rao.axes->omegas[w]),
                             csv_number(rao.axes->encounter_frequency(s, h, w)),
                             csv_number(2.0 * pi / rao.axes->omegas[w]), name(d), csv_number(amp), r_ ? "rad/m" : "m/m",
                             csv_number(phase_deg(v, scale)), csv_number(v.real()), csv_number(v.imag()),
                             csv_number(r_ ? rad_to_deg(amp) : amp));
        }
      }
  return out;
}

}  // namespace seastrip::report
