// report/ch05_report.cpp — "5. HYDROMECHANIC COEFFICIENTS" and coefficients.csv.
#include <cmath>

#include <fmt/format.h>

#include "core/dof.hpp"
#include "report/report.hpp"
#include "report/table.hpp"

namespace seastrip::report {

namespace {
const std::string double_rule = std::string(100, '=') + "\n";

/// The problem's own scale of a_kj, b_kj, c_kj (k, j = 0..5): rho nabla, rho nabla sqrt(g/L) and
/// rho g nabla/L, times L for each rotational index.  Round-off (<= 1e-12 of it, e.g. A35 of a
/// fore-and-aft symmetric barge at zero speed) is printed as 0.
struct CoefficientScales {
  double a, b, c, length;
  explicit CoefficientScales(const ch02::Ship& ship)
      : a(ship.hydrostatics.displacement),
        b(a * std::sqrt(ship.g / ship.lpp)),
        c(a * ship.g / ship.lpp),
        length(ship.lpp) {}
  [[nodiscard]] double factor(int k, int j) const { return (k >= 3 ? length : 1.0) * (j >= 3 ? length : 1.0); }
  [[nodiscard]] double A(const ch05::EncounterCoefficients& e, int k, int j) const {
    return printed_value(e.A(k, j), a * factor(k, j));
  }
  [[nodiscard]] double B(const ch05::EncounterCoefficients& e, int k, int j) const {
    return printed_value(e.B(k, j), b * factor(k, j));
  }
  [[nodiscard]] double C(const ch05::EncounterCoefficients& e, int k, int j) const {
    return printed_value(e.C(k, j), c * factor(k, j));
  }
};
}  // namespace

std::string ch05_part(const Results& r) {
  const auto& co = r.coefficients;
  std::string out =
      "\n" + double_rule +
      (co.strip_theory == ch05::StripTheory::modified
           ? " 5. HYDROMECHANIC COEFFICIENTS OF THE SHIP (report 815, ch.5; modified strip theory, STF 1970)\n"
           : " 5. HYDROMECHANIC COEFFICIENTS OF THE SHIP (report 815, ch.5; ordinary strip theory)\n") +
      double_rule;
  out += fmt::format(
      "\n About G; 2-D coefficients at |omega_e| (floor {:.4f} rad/s); restoring = exact hydrostatics{}.\n a_kj, "
      "b_kj, c_kj: force in mode k per unit motion in mode j (1 surge ... 6 yaw).\n",
      co.omega_e_floor,
      co.strip_theory == ch05::StripTheory::modified ? " (the speed terms are in a_kj, b_kj)" : " + speed terms");
  const Table tv({{"OMEGA_E", "rad/s", 9, 4, 'F'},
                  {"A33", "kg", 11, 3, 'E'},
                  {"B33", "kg/s", 11, 3, 'E'},
                  {"A35", "kg.m", 11, 3, 'E'},
                  {"B35", "kg.m/s", 11, 3, 'E'},
                  {"C35", "N", 11, 3, 'E'},
                  {"A53", "kg.m", 11, 3, 'E'},
                  {"B53", "kg.m/s", 11, 3, 'E'},
                  {"A55", "kg.m2", 11, 3, 'E'},
                  {"B55", "kg.m2/s", 11, 3, 'E'},
                  {"C55", "N.m", 11, 3, 'E'}});
  const Table tl({{"OMEGA_E", "rad/s", 9, 4, 'F'},
                  {"A22", "kg", 11, 3, 'E'},
                  {"B22", "kg/s", 11, 3, 'E'},
                  {"A24", "kg.m", 11, 3, 'E'},
                  {"B24", "kg.m/s", 11, 3, 'E'},
                  {"A26", "kg.m", 11, 3, 'E'},
                  {"B26", "kg.m/s", 11, 3, 'E'},
                  {"A44", "kg.m2", 11, 3, 'E'},
                  {"B44", "kg.m2/s", 11, 3, 'E'},
                  {"A66", "kg.m2", 11, 3, 'E'},
                  {"B66", "kg.m2/s", 11, 3, 'E'}});
  const CoefficientScales sc(r.ship);
  const int i2 = idx(Dof::sway), i3 = idx(Dof::heave), i4 = idx(Dof::roll), i5 = idx(Dof::pitch), i6 = idx(Dof::yaw);
  for (std::size_t s = 0; s < co.axes->n_speeds(); ++s) {
    const auto& vals = co.values[s];
    if (vals.empty()) continue;
    const auto& C = vals.front().C;
    out += fmt::format("\n SPEED {}   C33 = {:.4E} N/m   C44 = {:.4E} N.m   A11 = {:.4E} kg\n",
                       speed_text(r.conditions.speeds, s), C(i3, i3), C(i4, i4), vals.front().A(0, 0));
    out += "\n VERTICAL PLANE (heave, pitch)\n";
    out += tv.header();
    for (const auto& e : vals)
      out += tv.row({e.omega_e, sc.A(e, i3, i3), sc.B(e, i3, i3), sc.A(e, i3, i5), sc.B(e, i3, i5), sc.C(e, i3, i5),
                     sc.A(e, i5, i3), sc.B(e, i5, i3), sc.A(e, i5, i5), sc.B(e, i5, i5), sc.C(e, i5, i5)});
    out += "\n HORIZONTAL PLANE (sway, roll about G, yaw; potential roll damping only)\n";
    out += tl.header();
    for (const auto& e : vals)
      out += tl.row({e.omega_e, sc.A(e, i2, i2), sc.B(e, i2, i2), sc.A(e, i2, i4), sc.B(e, i2, i4), sc.A(e, i2, i6),
                     sc.B(e, i2, i6), sc.A(e, i4, i4), sc.B(e, i4, i4), sc.A(e, i6, i6), sc.B(e, i6, i6)});
  }
  return out;
}

void coefficients_csv(const Results& r, TextOut& out) {
  // omega_e = the |omega_e| (after the floor) the coefficients belong to; i, j = 1..6 (surge..yaw).
  out += "speed_ms,omega_e,i,j,added_mass,damping,restoring\n";
  const auto& co = r.coefficients;
  const CoefficientScales sc(r.ship);
  for (std::size_t s = 0; s < co.axes->n_speeds(); ++s)
    for (const auto& e : co.values[s])
      for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j)
          out += fmt::format("{},{},{},{},{},{},{}\n", csv_number(co.axes->speeds_ms[s]), csv_number(e.omega_e), i + 1,
                             j + 1, csv_number(sc.A(e, i, j)), csv_number(sc.B(e, i, j)), csv_number(sc.C(e, i, j)));
}

std::string coefficients_csv(const Results& r) {
  return render_text([&](TextOut& o) { coefficients_csv(r, o); });
}

}  // namespace seastrip::report
