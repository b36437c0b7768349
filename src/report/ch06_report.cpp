// report/ch06_report.cpp — "6. WAVE EXCITING FORCES AND MOMENTS" and wave_loads.csv.
#include <cmath>

#include <fmt/format.h>

#include "core/constants.hpp"
#include "core/dof.hpp"
#include "report/report.hpp"
#include "report/table.hpp"

namespace seastrip::report {

namespace {
const std::string double_rule = std::string(100, '=') + "\n";
}

double phase_deg(std::complex<double> v, double amplitude_scale) {
  // Phase of a response with an amplitude at round-off level is meaningless: print 0.
  if (std::abs(v) <= 1e-12 * amplitude_scale) return 0.0;
  const double p = rad_to_deg(std::arg(v));
  return p <= -180.0 + 1e-9 ? 180.0 : p;
}

double printed_amplitude(std::complex<double> v, double amplitude_scale) {
  return std::abs(v) <= 1e-12 * amplitude_scale ? 0.0 : std::abs(v);
}

double printed_value(double v, double scale) { return std::abs(v) <= 1e-12 * std::abs(scale) ? 0.0 : v; }

std::string ch06_part(const Results& r) {
  const auto& wl = r.wave_loads;
  std::string out = "\n" + double_rule +
                    " 6. WAVE EXCITING FORCES AND MOMENTS (report 815, ch.6; relative-motion concept)\n" + double_rule;
  out += fmt::format(
      "\n Per unit wave amplitude; phase relative to the wave elevation at G, F = Fa cos(omega_e t + eps).\n"
      " Equivalent orbital motion: {}; end terms: {}{}.\n",
      r.wave_loads.orbital == ch06::OrbitalVelocity::area_mean
          ? "area mean of the orbital acceleration"
          : "equivalent elevation (vertical), area mean (horizontal)",
      r.wave_loads.end_terms ? "kept" : "dropped",
      r.wave_loads.strip_theory == ch05::StripTheory::modified
          ? "; modified strip theory (Salvesen, Tuck & Faltinsen 1970): N' inside D/Dt as in ch.5"
          : "");
  const Table tf({{"OMEGA", "rad/s", 8, 4, 'F'},
                  {"OMEGA_E", "rad/s", 9, 4, 'F'},
                  {"L/LPP", "-", 8, 3, 'F'},
                  {"X_A", "N/m", 11, 3, 'E'},
                  {"EPS_X", "deg", 7, 1, 'F'},
                  {"Y_A", "N/m", 11, 3, 'E'},
                  {"EPS_Y", "deg", 7, 1, 'F'},
                  {"Z_A", "N/m", 11, 3, 'E'},
                  {"EPS_Z", "deg", 7, 1, 'F'},
                  {"K_A", "N.m/m", 11, 3, 'E'},
                  {"EPS_K", "deg", 7, 1, 'F'},
                  {"M_A", "N.m/m", 11, 3, 'E'},
                  {"EPS_M", "deg", 7, 1, 'F'},
                  {"N_A", "N.m/m", 11, 3, 'E'},
                  {"EPS_N", "deg", 7, 1, 'F'}});
  const double fscale = r.ship.rho * r.ship.g * r.ship.hydrostatics.waterplane_area;
  for (std::size_t s = 0; s < wl.axes->n_speeds(); ++s)
    for (std::size_t h = 0; h < wl.axes->n_headings(); ++h) {
      out += fmt::format("\n SPEED {}   WAVE HEADING {:.1f} deg\n", speed_text(r.conditions.speeds, s),
                         rad_to_deg(wl.axes->headings_rad[h]));
      out += tf.header();
      for (std::size_t w = 0; w < wl.axes->n_frequencies(); ++w) {
        const auto& F = wl.at(s, h, w);
        const double lam = 2.0 * pi / wl.axes->wave_numbers[w] / r.ship.lpp;
        const double ms = fscale * r.ship.lpp;
        out += tf.row({wl.axes->omegas[w], wl.axes->encounter_frequency(s, h, w), lam, printed_amplitude(F(0), fscale),
                       phase_deg(F(0), fscale), printed_amplitude(F(1), fscale), phase_deg(F(1), fscale),
                       printed_amplitude(F(2), fscale), phase_deg(F(2), fscale), printed_amplitude(F(3), ms),
                       phase_deg(F(3), ms), printed_amplitude(F(4), ms), phase_deg(F(4), ms),
                       printed_amplitude(F(5), ms), phase_deg(F(5), ms)});
      }
    }
  return out;
}

void wave_loads_csv(const Results& r, TextOut& out) {
  // amplitude per unit wave amplitude: N/m (surge, sway, heave), N.m/m (roll, pitch, yaw);
  // phase_deg: F = F_a cos(omega_e t + phase) relative to the wave elevation at G.
  out += "speed_ms,heading_deg,omega,omega_e,dof,amplitude,phase_deg\n";
  const auto& wl = r.wave_loads;
  const double fscale = r.ship.rho * r.ship.g * r.ship.hydrostatics.waterplane_area;
  for (std::size_t s = 0; s < wl.axes->n_speeds(); ++s)
    for (std::size_t h = 0; h < wl.axes->n_headings(); ++h)
      for (std::size_t w = 0; w < wl.axes->n_frequencies(); ++w) {
        const auto& F = wl.at(s, h, w);
        for (Dof d : all_dofs) {
          const auto v = F(idx(d));
          const double sc = is_rotation(d) ? fscale * r.ship.lpp : fscale;
          out += fmt::format("{},{},{},{},{},{},{}\n", csv_number(wl.axes->speeds_ms[s]),
                             csv_number(rad_to_deg(wl.axes->headings_rad[h])), csv_number(wl.axes->omegas[w]),
                             csv_number(wl.axes->encounter_frequency(s, h, w)), name(d),
                             csv_number(printed_amplitude(v, sc)), csv_number(phase_deg(v, sc)));
        }
      }
}

std::string wave_loads_csv(const Results& r) {
  return render_text([&](TextOut& o) { wave_loads_csv(r, o); });
}

}  // namespace seastrip::report
