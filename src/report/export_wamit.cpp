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
  for (std::size_t s = 0; s < r.rao.n_speeds(); ++s)
    if (r.rao.speeds_ms[s] == 0.0) return s;
  return none;
}

/// WAMIT E-format number, always separated from its neighbour by a blank.
std::string e(double v) {
  if (v == 0.0 || !std::isfinite(v)) v = 0.0;  // -0 written as 0
  return fmt::format(" {:13.6E}", v);
}

int rot(std::size_t i) { return i >= 3 ? 1 : 0; }

/// Rows "PER BETA I Mod Pha Re Im" of one complex vector per period and heading.
void complex_rows(std::string& out, double per, double beta_deg, const std::complex<double>* v, const double* scale) {
  double largest = 0.0;
  for (std::size_t i = 0; i < 6; ++i) largest = std::max(largest, std::abs(v[i] / scale[i]));
  for (std::size_t i = 0; i < 6; ++i) {
    std::complex<double> x = v[i] / scale[i];
    if (std::abs(x) <= 1e-10 * largest) x = 0.0;  // round-off of a mode that is zero by symmetry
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
    throw UsageError("--export wamit: the run has no zero speed (WAMIT's formats have no forward speed); add 0 to "
                     "SPEEDS");
  const double rho = r.ship.rho, g = r.ship.g, L = options.ulen;
  const auto& rao = r.rao;
  const auto& cf = r.coefficients;
  const auto& wl = r.wave_loads;

  std::string f1;
  for (std::size_t w = 0; w < rao.n_frequencies(); ++w) {
    const double om = rao.omegas[w];
    const double per = 2.0 * pi / om;
    const auto& c = cf.at(s0, 0, w);
    for (std::size_t i = 0; i < 6; ++i)
      for (std::size_t j = 0; j < 6; ++j) {
        const double Lk = std::pow(L, 3 + rot(i) + rot(j));
        const auto ii = static_cast<Eigen::Index>(i), jj = static_cast<Eigen::Index>(j);
        f1 += e(per) + fmt::format(" {:5d} {:5d}", i + 1, j + 1) + e(c.A(ii, jj) / (rho * Lk)) +
              e(c.B(ii, jj) / (rho * om * Lk)) + "\n";
      }
  }

  std::string f3, f4;
  double force_scale[6], motion_scale[6];
  for (std::size_t i = 0; i < 6; ++i) {
    force_scale[i] = rho * g * 1.0 * std::pow(L, 2 + rot(i));  // A = 1 m
    motion_scale[i] = 1.0 / std::pow(L, rot(i));               // A / ULEN^n
  }
  for (std::size_t w = 0; w < rao.n_frequencies(); ++w) {
    const double per = 2.0 * pi / rao.omegas[w];
    for (std::size_t h = 0; h < rao.n_headings(); ++h) {
      const double beta = rad_to_deg(rao.headings_rad[h]);
      complex_rows(f3, per, beta, wl.at(s0, h, w).data(), force_scale);
      complex_rows(f4, per, beta, rao.at(s0, h, w).data(), motion_scale);
    }
  }

  std::string hst;
  const auto& C = cf.values[s0].front().C;
  for (std::size_t i = 0; i < 6; ++i)
    for (std::size_t j = 0; j < 6; ++j) {
      const double Lk = std::pow(L, 2 + rot(i) + rot(j));
      hst += fmt::format(" {:5d} {:5d}", i + 1, j + 1) +
             e(C(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) / (rho * g * Lk)) + "\n";
    }
  return {{deck_name + ".1", f1}, {deck_name + ".3", f3}, {deck_name + ".4", f4}, {deck_name + ".hst", hst}};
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
      "# units: amplitude, re, im in m/m for surge, sway, heave and deg/m for roll, pitch, yaw (amplitude_unit)\n"
      "speed_ms,heading_deg,omega_rad_s,omega_e_rad_s,period_s,dof,amplitude,amplitude_unit,phase_lead_deg,re,im\n",
      SEASTRIP_VERSION, csv_number(ship.lpp), csv_number(ship.breadth), csv_number(ship.draught), csv_number(ship.rho),
      csv_number(ship.g), csv_number(ship.loading.xg), csv_number(ship.loading.kg),
      csv_number(ship.loading.kg - ship.draught));
  for (std::size_t s = 0; s < rao.n_speeds(); ++s)
    for (std::size_t h = 0; h < rao.n_headings(); ++h)
      for (std::size_t w = 0; w < rao.n_frequencies(); ++w) {
        const auto& m = rao.at(s, h, w);
        const double k = rao.wave_numbers[w];
        for (Dof d : all_dofs) {
          const bool r_ = is_rotation(d);
          const double scale = r_ ? k : 1.0;
          const double amp = printed_amplitude(m(idx(d)), scale);
          const std::complex<double> v = amp > 0.0 ? m(idx(d)) : std::complex<double>{};
          const double f = r_ ? rad_to_deg(1.0) : 1.0;
          out += fmt::format("{},{},{},{},{},{},{},{},{},{},{}\n", csv_number(rao.speeds_ms[s]),
                             csv_number(rad_to_deg(rao.headings_rad[h])), csv_number(rao.omegas[w]),
                             csv_number(rao.omega_e[rao.flat(s, h, w)]), csv_number(2.0 * pi / rao.omegas[w]), name(d),
                             csv_number(f * amp), r_ ? "deg/m" : "m/m", csv_number(phase_deg(v, scale)),
                             csv_number(f * v.real()), csv_number(f * v.imag()));
        }
      }
  return out;
}

}  // namespace seastrip::report
