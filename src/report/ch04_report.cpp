// report/ch04_report.cpp — "4. VISCOUS DAMPING" and roll_damping.csv.
#include <cmath>

#include <fmt/format.h>

#include "core/constants.hpp"
#include "report/report.hpp"
#include "report/table.hpp"

namespace seastrip::report {

namespace {
const std::string double_rule = std::string(100, '=') + "\n";

const char* method_name(ch04::RollDampingMethod m) {
  switch (m) {
    case ch04::RollDampingMethod::ikeda: return "IKEDA (Ikeda, Himeno & Tanaka 1978 components)";
    case ch04::RollDampingMethod::decay: return "DECAY (free-rolling test extinction coefficients)";
    case ch04::RollDampingMethod::none: return "NONE (potential damping only)";
  }
  return "?";
}

void line(std::string& out, const char* label, double v, const char* unit) {
  const std::string num = (std::abs(v) >= 1e6 || (std::abs(v) < 1e-3 && v != 0.0)) ? expo(v, 14, 6) : fixed(v, 14, 5);
  out += fmt::format("   {:<52} {} {}\n", label, num, unit);
}
}  // namespace

std::string ch04_part(const Results& r) {
  const ch04::ViscousDamping& v = r.viscous;
  const ch04::RollHull& h = v.hull;
  std::string out = "\n" + double_rule + " 4. VISCOUS DAMPING (report 815, ch.4)\n" + double_rule;

  out +=
      "\n 4.1 VISCOUS SURGE DAMPING: N11 = dR/dV of the still-water resistance, acting at the centroid of\n"
      "     the wetted surface z_R; N15 = N51 = (z_R - z_G) N11, N55 = (z_R - z_G)^2 N11\n\n";
  const Table ts({{"SPEED", "m/s", 9, 3, 'F'},
                  {"R", "kN", 12, 3, 'F'},
                  {"N11", "kN.s/m", 12, 4, 'F'},
                  {"ZR-ZG", "m", 9, 3, 'F'},
                  {"N15", "kN.s", 12, 3, 'F'},
                  {"N55", "kN.m.s", 12, 3, 'F'}});
  out += ts.header();
  for (const auto& s : v.surge)
    out += ts.row({s.speed_ms, s.resistance / 1e3, s.n11 / 1e3, s.lever, s.n15 / 1e3, s.n55 / 1e3});

  out += "\n 4.2 ROLL DAMPING about G, equivalent linear (energy per cycle)\n\n";
  out += fmt::format("   {:<52} {}\n", "Method (ROLL_DAMPING)", method_name(v.method));
  line(out, "Linearisation amplitude (ROLL_AMPLITUDE)", rad_to_deg(v.roll_amplitude), "deg");
  line(out, "Natural roll frequency omega0 (zero speed)", v.omega0, "rad/s");
  if (v.omega0 > 0.0) line(out, "Natural roll period", 2.0 * pi / v.omega0, "s");
  line(out, "Roll inertia I_xx = m k_xx^2", h.inertia_xx, "kg.m^2");
  line(out, "Restoring c44 = rho g nabla GM_T", h.c44, "N.m/rad");
  line(out, "OG, G below the still-water line", h.og, "m");
  line(out, "Wetted surface S_f (section girths)", h.wetted_surface, "m^2");
  line(out, "Height of its centroid z_R above base", h.z_wetted_centroid, "m");
  line(out, "Kato's friction radius r_f", h.friction_radius, "m");
  line(out, "Kinematic viscosity nu", h.fluid.nu, "m^2/s");
  line(out, "Midship coefficient C_M", h.cm, "-");
  line(out, "Lift slope k_N (kappa from C_M)", h.lift_slope, "-");
  for (std::size_t k = 0; k < h.bilge_keels.size(); ++k) {
    const auto& bk = h.bilge_keels[k];
    out += fmt::format("   Bilge keel pair {}: length {:.3f} m, breadth {:.3f} m, x = {:.3f} .. {:.3f} m\n", k + 1,
                       bk.length, bk.breadth, bk.x_centre - 0.5 * bk.length, bk.x_centre + 0.5 * bk.length);
    if (!bk.placed.empty()) out += fmt::format("      (middle at x = {:.3f} m: {})\n", bk.x_centre, bk.placed);
  }
  if (h.bilge_keels.empty()) out += "   No bilge keels\n";

  out += "\n Bilge radius per section: R_B from the offsets (45-degree point), R_B(SIGMA) Ikeda's area estimate\n\n";
  const Table tb({{"STATION", "", 8, 0, 'I'},
                  {"X", "m", 10, 3, 'F'},
                  {"SIGMA", "-", 8, 4, 'F'},
                  {"R_B", "m", 9, 3, 'F'},
                  {"R_B(SIGMA)", "m", 11, 3, 'F'},
                  {"C_R", "-", 9, 4, 'F'}});
  out += tb.header();
  for (std::size_t i = 0; i < r.ship.n_sections(); ++i) {
    const auto& s = r.ship.sections[i];
    out += tb.row({s.number, s.x, s.area_coefficient, h.bilge_radius[i], h.bilge_radius_area[i], h.eddy_cr[i]});
  }

  if (v.table.empty()) return out + "\n   (no roll damping table)\n";
  out +=
      "\n Components [kN.m.s/rad]: F friction, E eddy, L lift, W wave (potential, reported only: ch.5 has it),\n"
      " BKN/BKH bilge keel normal force / hull pressure, DECAY excess of a decay test over its wave part;\n"
      " VISC = TOTAL - W is what is added to the potential b44. Frequencies omega0 x (0.5 .. 1.5).\n";
  const Table tr({{"OMEGA", "rad/s", 7, 3, 'F'},
                  {"W/W0", "-", 5, 2, 'F'},
                  {"AMP", "deg", 5, 1, 'F'},
                  {"F", "", 10, 1, 'F'},
                  {"E", "", 10, 1, 'F'},
                  {"L", "", 10, 1, 'F'},
                  {"W", "", 10, 1, 'F'},
                  {"BKN", "", 10, 1, 'F'},
                  {"BKH", "", 10, 1, 'F'},
                  {"DECAY", "", 10, 1, 'F'},
                  {"TOTAL", "", 10, 1, 'F'},
                  {"VISC", "", 10, 1, 'F'}});
  const Table tk({{"OMEGA", "rad/s", 7, 3, 'F'},
                  {"W/W0", "-", 5, 2, 'F'},
                  {"AMP", "deg", 5, 1, 'F'},
                  {"F", "", 8, 4, 'F'},
                  {"E", "", 8, 4, 'F'},
                  {"L", "", 8, 4, 'F'},
                  {"W", "", 8, 4, 'F'},
                  {"BKN", "", 8, 4, 'F'},
                  {"BKH", "", 8, 4, 'F'},
                  {"DECAY", "", 8, 4, 'F'},
                  {"TOTAL", "", 8, 4, 'F'},
                  {"VISC", "", 8, 4, 'F'},
                  {"B44_HAT", "", 9, 5, 'F'}});
  const double nondim = r.ship.rho * h.volume * h.breadth * h.breadth / std::sqrt(h.breadth / (2.0 * r.ship.g));
  for (std::size_t si = 0; si < v.speeds.size(); ++si) {
    out += fmt::format("\n SPEED {:.3f} m/s (Fn {:.3f}): roll damping [kN.m.s/rad]\n", v.speeds[si],
                       v.speeds[si] / std::sqrt(r.ship.g * r.ship.lpp));
    out += tr.header();
    for (std::size_t oi = 0; oi < v.omegas.size(); ++oi)
      for (std::size_t ai = 0; ai < v.amplitudes.size(); ++ai) {
        const auto& p = v.at(si, oi, ai);
        const auto& b = p.b;
        out += tr.row({p.omega, p.omega / v.omega0, rad_to_deg(p.roll_amplitude), b.friction / 1e3, b.eddy / 1e3,
                       b.lift / 1e3, b.wave / 1e3, b.bilge_keel_normal / 1e3, b.bilge_keel_hull / 1e3,
                       b.decay_excess / 1e3, b.total / 1e3, b.viscous() / 1e3});
      }
    out += fmt::format(
        "\n SPEED {:.3f} m/s: as fractions of critical damping 2 sqrt((I_xx + a44(omega)) c44) [-];\n"
        " B44_HAT = TOTAL/(rho nabla B^2) sqrt(B/(2 g))\n",
        v.speeds[si]);
    out += tk.header();
    for (std::size_t oi = 0; oi < v.omegas.size(); ++oi)
      for (std::size_t ai = 0; ai < v.amplitudes.size(); ++ai) {
        const auto& p = v.at(si, oi, ai);
        const auto& b = p.b;
        const double c = p.critical;
        out += tk.row({p.omega, p.omega / v.omega0, rad_to_deg(p.roll_amplitude), b.friction / c, b.eddy / c,
                       b.lift / c, b.wave / c, b.bilge_keel_normal / c, b.bilge_keel_hull / c, b.decay_excess / c,
                       b.total / c, b.viscous() / c, b.total / nondim});
      }
  }
  return out;
}

void roll_damping_csv(const Results& r, TextOut& out) {
  // bilge_keel = normal + hull; total also contains the decay excess on the DECAY route [N m s/rad].
  out += "speed_ms,omega,roll_amplitude_deg,friction,eddy,lift,wave,bilge_keel,total\n";
  for (const auto& p : r.viscous.table) {
    const auto& b = p.b;
    out += fmt::format("{},{},{},{},{},{},{},{},{}\n", csv_number(p.speed_ms), csv_number(p.omega),
                       csv_number(rad_to_deg(p.roll_amplitude)), csv_number(b.friction), csv_number(b.eddy),
                       csv_number(b.lift), csv_number(b.wave), csv_number(b.bilge_keel()), csv_number(b.total));
  }
}

std::string roll_damping_csv(const Results& r) {
  return render_text([&](TextOut& o) { roll_damping_csv(r, o); });
}

}  // namespace seastrip::report
