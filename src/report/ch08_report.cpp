// report/ch08_report.cpp — "8. SHEAR FORCES, BENDING AND TORSIONAL MOMENTS", loads.csv and
// still_water_loads.csv.
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "core/constants.hpp"
#include "report/report.hpp"
#include "report/table.hpp"

namespace seastrip::report {

namespace {
const std::string double_rule = std::string(100, '=') + "\n";

/// Force components (shears) scale with rho g nabla, moments with rho g nabla L.
double scale_of(const ch08::StructuralLoads& L, std::size_t component) {
  return component == 0 || component == 2 ? L.force_scale : L.moment_scale;
}

/// |v|, with round-off (below 1e-12 of the problem's scale) printed as 0.
double amplitude(std::complex<double> v, double scale) { return printed_amplitude(v, scale); }
}  // namespace

std::string ch08_part(const Results& r) {
  const auto& L = r.structural_loads;
  if (L.empty()) return {};
  const auto& md = L.mass;
  const auto& ld = r.ship.loading;
  std::string out = "\n" + double_rule + " 8. SHEAR FORCES, BENDING AND TORSIONAL MOMENTS (report 815, ch.8)\n" +
                    double_rule;
  out +=
      "\n Loads on the part of the ship AFT of the cut (external minus inertia), ship axes, per unit wave amplitude.\n"
      " Shear: resultant, z up / y to port. Vertical bending: about the transverse axis through (x_cut, KG), > 0 sagging.\n"
      " Lateral bending: int (x_cut - x) q_y dx (> 0 concave to port). Torsion: about the longitudinal axis at the\n"
      " torsion height, right-handed about +x (starboard down). Phases: load = amplitude cos(omega_e t + eps),\n"
      " eps relative to the wave elevation at G.\n";
  out += fmt::format("\n MASS DISTRIBUTION ({})\n",
                     md.defaulted ? (md.quadratic_default ? "default: rho A_s (c0 + c1 x + c2 x^2) at the height of G"
                                                          : "default: rho A_s (c0 + c1 x) at the height of G")
                                  : "MASS_DISTRIBUTION cards");
  const Table tm({{"QUANTITY", "", 34, 0, 'S'}, {"DISTRIBUTION", "", 14, 5, 'E'}, {"LOADING", "", 14, 5, 'E'}});
  out += tm.header();
  out += tm.row({"mass [kg]", md.mass, ld.mass});
  out += tm.row({"LCG forward of AP [m]", md.xg, ld.xg});
  out += tm.row({"KG above base [m]", md.kg, ld.kg});
  out += tm.row({"I_xx point masses + own k_xx [kg m2]", md.ixx, ld.mass * ld.kxx * ld.kxx});
  out += tm.row({"I_yy point masses [kg m2]", md.iyy, ld.mass * ld.kyy * ld.kyy});
  out += tm.row({"I_zz point masses [kg m2]", md.izz, ld.mass * ld.kzz * ld.kzz});
  out += fmt::format(
      " Local rotary inertia per unit mass (loading minus point masses): roll {:.4g}, pitch {:.4g}, "
      "yaw {:.4g} m2\n",
      md.r2_roll, md.r2_pitch, md.r2_yaw);
  out += fmt::format(
      "\n STILL WATER LOADS (report 815, ch.8.1); equilibrium correction: sinkage {:.4g} m, trim {:.4g} "
      "rad (bow down > 0)\n",
      printed_value(L.still_water.sinkage, L.moment_scale / L.force_scale),  // scale: L
      printed_value(L.still_water.trim, 1.0));
  const Table ts({{"X", "m", 10, 3, 'F'}, {"SHEAR", "N", 14, 5, 'E'}, {"BENDING", "N m", 14, 5, 'E'}});
  out += ts.header();
  for (std::size_t i = 0; i < L.still_water.x.size(); ++i)
    out += ts.row({L.still_water.x[i], L.still_water.shear[i], L.still_water.bending[i]});

  // Dynamic loads at the cut nearest to midship, every speed and heading; all cuts in loads.csv.
  std::size_t cm = 0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t c = 0; c < L.n_cuts(); ++c)
    if (std::abs(L.cuts[c] - 0.5 * r.ship.lpp) < best) {
      best = std::abs(L.cuts[c] - 0.5 * r.ship.lpp);
      cm = c;
    }
  out += fmt::format(
      "\n DYNAMIC LOADS (report 815, ch.8.2-8.4) at the cut x = {:.3f} m (nearest to L_pp/2); torsion "
      "axis {:.3f} m above base; all {} cuts in loads.csv\n",
      L.n_cuts() > 0 ? L.cuts[cm] : 0.0, L.torsion_axis, L.n_cuts());
  out += fmt::format(
      " End closure (loads just forward of the bow, ~0): max |shear| / (rho g nabla) = {:.2e}, "
      "max |moment| / (rho g nabla L_pp) = {:.2e}\n",
      L.max_closure_force(), L.max_closure_moment());
  if (L.n_cuts() == 0) return out;
  const Table t({{"OMEGA", "rad/s", 8, 4, 'F'},
                 {"V_SHEAR", "N/m", 11, 4, 'E'},
                 {"EPS", "deg", 7, 1, 'F'},
                 {"V_BEND", "Nm/m", 11, 4, 'E'},
                 {"EPS", "deg", 7, 1, 'F'},
                 {"L_SHEAR", "N/m", 11, 4, 'E'},
                 {"EPS", "deg", 7, 1, 'F'},
                 {"L_BEND", "Nm/m", 11, 4, 'E'},
                 {"EPS", "deg", 7, 1, 'F'},
                 {"TORSION", "Nm/m", 11, 4, 'E'},
                 {"EPS", "deg", 7, 1, 'F'}});
  for (std::size_t s = 0; s < L.axes->n_speeds(); ++s)
    for (std::size_t h = 0; h < L.axes->n_headings(); ++h) {
      out += fmt::format("\n SPEED {}   WAVE HEADING {:.1f} deg\n", speed_text(r.conditions.speeds, s),
                         rad_to_deg(L.axes->headings_rad[h]));
      out += t.header();
      for (std::size_t w = 0; w < L.axes->n_frequencies(); ++w) {
        const auto& v = L.at(s, h, w, cm);
        auto a = [&](std::size_t j) { return amplitude(v[j], scale_of(L, j)); };
        auto p = [&](std::size_t j) { return phase_deg(v[j], scale_of(L, j)); };
        out += t.row({L.axes->omegas[w], a(0), p(0), a(1), p(1), a(2), p(2), a(3), p(3), a(4), p(4)});
      }
    }
  return out;
}

void loads_csv(const Results& r, TextOut& out) {
  // amplitude per metre wave amplitude (N/m, N m/m); phase_deg: eps of amplitude cos(omega_e t + eps)
  // relative to the wave elevation at G; x_cut forward of the AP [m].
  const auto& L = r.structural_loads;
  out += "speed_ms,heading_deg,omega,x_cut,component,amplitude,phase_deg\n";
  for (std::size_t s = 0; s < L.axes->n_speeds(); ++s)
    for (std::size_t h = 0; h < L.axes->n_headings(); ++h)
      for (std::size_t w = 0; w < L.axes->n_frequencies(); ++w)
        for (std::size_t c = 0; c < L.n_cuts(); ++c) {
          const auto& v = L.at(s, h, w, c);
          for (std::size_t j = 0; j < 5; ++j)
            out += fmt::format("{},{},{},{},{},{},{}\n", csv_number(L.axes->speeds_ms[s]),
                               csv_number(rad_to_deg(L.axes->headings_rad[h])), csv_number(L.axes->omegas[w]),
                               csv_number(L.cuts[c]), ch08::component_names[j],
                               csv_number(amplitude(v[j], scale_of(L, j))), csv_number(phase_deg(v[j], scale_of(L, j))));
        }
}

std::string loads_csv(const Results& r) {
  return render_text([&](TextOut& o) { loads_csv(r, o); });
}

void still_water_loads_csv(const Results& r, TextOut& out) {
  // x forward of the AP [m]; shear force [N], bending moment [N m] (> 0 sagging).
  const auto& sw = r.structural_loads.still_water;
  out += "x,shear_force,bending_moment\n";
  for (std::size_t i = 0; i < sw.x.size(); ++i)
    out += fmt::format("{},{},{}\n", csv_number(sw.x[i]), csv_number(sw.shear[i]), csv_number(sw.bending[i]));
}

std::string still_water_loads_csv(const Results& r) {
  return render_text([&](TextOut& o) { still_water_loads_csv(r, o); });
}

}  // namespace seastrip::report
