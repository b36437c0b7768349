// report/ch09_report.cpp — "9. ADDED RESISTANCE IN REGULAR WAVES" and added_resistance.csv.
#include <fmt/format.h>

#include "core/constants.hpp"
#include "report/report.hpp"
#include "report/table.hpp"

namespace seastrip::report {

namespace {
const std::string double_rule = std::string(100, '=') + "\n";
}

std::string ch09_part(const Results& r) {
  const auto& ar = r.added_resistance;
  std::string out = "\n" + double_rule + " 9. ADDED RESISTANCE IN REGULAR WAVES (report 815, ch.9)\n" + double_rule;
  out += fmt::format(
      "\n Mean added resistance per unit wave amplitude squared, R_AW/zeta_a^2 [N/m2] (> 0: extra resistance),\n"
      " and SIGMA = R_AW/(rho g zeta_a^2 B^2/L), rho g B^2/L = {:.6g} N/m2.\n"
      " RE: radiated energy method (Gerritsma & Beukelman 1972), vertical part RE_V and lateral part RE_LAT\n"
      "     (oblique extension{}): R_AW = -(k cos mu/(2 omega_e)) int [b_zz' V_za^2 + b_yy' V_ya^2] dx.\n"
      " IP: integrated pressure method (Boese 1970): waterline part IP_WL = -(rho g/2) int s_a^2 dy_w/dx dx,\n"
      "     pitch part IP_TH = (1/2) rho nabla omega_e^2 z_a theta_a cos(eps_z - eps_theta).\n"
      " FLAGS (the value is still printed; it is always finite):\n"
      "   S   lambda/L < {:.3g}: both methods miss the reflection of short waves and under-predict R_AW.\n"
      "   V0  zero speed: the radiated energy method has no diffraction part (outside its basis); use IP.\n"
      "   WE  |omega_e| < {:.4g} rad/s (following seas, omega_e -> 0): coefficients and the factor 1/omega_e of RE\n"
      "       use the floor; RE there is not reliable (it changes sign through omega_e = 0).\n"
      "   F   following and stern-quartering seas with speed (cos mu > 0): RE applies the damping at the low\n"
      "       omega_e to the orbital velocity of the shorter wave; RE is not reliable there; use IP.\n"
      " Beam seas: RE = 0 by construction (cos mu = 0).\n",
      ar.scale, ar.lateral ? ", included" : ", switched off", ar.short_wave_ratio, ar.omega_e_floor);
  const Table t({{"OMEGA", "rad/s", 8, 4, 'F'},
                 {"OMEGA_E", "rad/s", 9, 4, 'F'},
                 {"L/LPP", "-", 8, 3, 'F'},
                 {"RE R_AW", "N/m2", 12, 4, 'E'},
                 {"RE SIGMA", "-", 10, 4, 'F'},
                 {"RE_V", "-", 9, 4, 'F'},
                 {"RE_LAT", "-", 9, 4, 'F'},
                 {"IP R_AW", "N/m2", 12, 4, 'E'},
                 {"IP SIGMA", "-", 10, 4, 'F'},
                 {"IP_WL", "-", 9, 4, 'F'},
                 {"IP_TH", "-", 9, 4, 'F'},
                 {"FLAGS", "", 10, 0, 'S'}});
  for (std::size_t s = 0; s < ar.axes->n_speeds(); ++s)
    for (std::size_t h = 0; h < ar.axes->n_headings(); ++h) {
      out += fmt::format(
          "\n SPEED {}   WAVE HEADING {:.1f} deg   (SIGMA parts: RE_V, RE_LAT, "
          "IP_WL, IP_TH)\n",
          speed_text(r.conditions.speeds, s), rad_to_deg(ar.axes->headings_rad[h]));
      out += t.header();
      for (std::size_t w = 0; w < ar.axes->n_frequencies(); ++w) {
        const auto& e = ar.at(s, h, w);
        const double lam = 2.0 * pi / ar.axes->wave_numbers[w] / ar.lpp;
        // round-off (<= 1e-12 rho g B^2/L, e.g. a symmetric hull in beam seas) is printed as 0
        auto v = [&](double raw) { return printed_value(raw, ar.scale); };
        out += t.row({ar.axes->omegas[w], ar.axes->encounter_frequency(s, h, w), lam, v(e.radiated_energy()),
                      v(e.radiated_energy()) / ar.scale, v(e.radiated_vertical) / ar.scale,
                      v(e.radiated_lateral) / ar.scale, v(e.integrated_pressure()),
                      v(e.integrated_pressure()) / ar.scale, v(e.pressure_waterline) / ar.scale,
                      v(e.pressure_pitch) / ar.scale, ch09::flag_codes(e.flags)});
      }
    }
  return out;
}

void added_resistance_csv(const Results& r, TextOut& out) {
  // R_aw/zeta_a^2 [N/m^2] (raw_per_za2) and sigma_aw = R_aw/(rho g zeta_a^2 B^2/L) [-] of each method;
  // omega_e signed [rad/s]; wave_length [m]. Validity flags are printed in the report part (ch.9).
  // Round-off (<= 1e-12 of rho g B^2/L in R_aw/zeta_a^2, 1e-12 in sigma_aw) is printed as 0.
  out += "speed_ms,heading_deg,omega,omega_e,wave_length,method,raw_per_za2,sigma_aw\n";
  const auto& ar = r.added_resistance;
  for (std::size_t s = 0; s < ar.axes->n_speeds(); ++s)
    for (std::size_t h = 0; h < ar.axes->n_headings(); ++h)
      for (std::size_t w = 0; w < ar.axes->n_frequencies(); ++w)
        for (ch09::Method m : ch09::all_methods)
          out += fmt::format("{},{},{},{},{},{},{},{}\n", csv_number(ar.axes->speeds_ms[s]),
                             csv_number(rad_to_deg(ar.axes->headings_rad[h])), csv_number(ar.axes->omegas[w]),
                             csv_number(ar.axes->encounter_frequency(s, h, w)),
                             csv_number(2.0 * pi / ar.axes->wave_numbers[w]), ch09::name(m),
                             csv_number(printed_value(ar.per_za2(m, s, h, w), ar.scale)),
                             csv_number(printed_value(ar.sigma(m, s, h, w), 1.0)));
}

std::string added_resistance_csv(const Results& r) {
  return render_text([&](TextOut& o) { added_resistance_csv(r, o); });
}

}  // namespace seastrip::report
