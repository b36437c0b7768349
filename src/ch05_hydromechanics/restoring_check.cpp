// ch05_hydromechanics/restoring_check.cpp — the sign of the restoring terms at speed [R815 ch.5].
//
// With forward speed the strip operator adds speed terms to the restoring: c55 gets
// -V int N33' x dx + V^2 int M33'_x x dx (R815 ch.5.5; Gerritsma & Beukelman 1967), c35 likewise.
// At high Froude numbers these can outweigh the hydrostatic rho g (nabla GM_L + A_w (x_F - x_G)^2):
// c55 < 0 is a pitch "restoring" that pushes the ship away from equilibrium, and the pitch
// response near the natural frequency becomes unbounded (Wigley III at Fn 0.6: c55 = -1516 N m
// against +2835 N m at rest, pitch up to 13 rad/m). Ordinary strip theory assumes a slender ship
// at moderate speed (Korvin-Kroukovsky & Jacobs 1957; Salvesen, Tuck & Faltinsen 1970 found it
// useful up to Fn ~ 0.4; Journee 1992 compared Wigley hulls at Fn 0.2-0.4); the program does not
// refuse higher speeds, but says so when the method has visibly left its range.
#include <cmath>
#include <cstddef>
#include <limits>

#include <fmt/format.h>

#include "ch05_hydromechanics/ch05_hydromechanics.hpp"
#include "core/dof.hpp"

namespace seastrip::ch05 {

void warn_restoring_sign_changes(const ch02::Ship& ship, const ShipCoefficients& coefficients, Diagnostics& diag) {
  // The hydrostatic (zero-speed) diagonal restoring, as strip_coefficients sets it [R815 ch.2.4].
  const auto& h = ship.hydrostatics;
  const double rho_g = ship.rho * ship.g;
  const double lever_f = h.lcf - ship.loading.xg;
  struct Term {
    int dof;
    const char* name;
    const char* unit;
    double at_rest;
  };
  const Term terms[] = {
      {idx(Dof::heave), "heave restoring c33", "N/m", rho_g * h.waterplane_area},
      {idx(Dof::roll), "roll restoring c44", "N m", rho_g * h.volume * h.gm_t},
      {idx(Dof::pitch), "pitch restoring c55", "N m",
       rho_g * (h.volume * h.gm_l + h.waterplane_area * lever_f * lever_f)},
  };
  const double sqrt_gl = std::sqrt(ship.g * ship.lpp);
  for (const Term& t : terms) {
    if (!(t.at_rest > 0.0)) continue;  // no hydrostatic stability to lose (ch.2 reports it)
    const std::size_t dof = static_cast<std::size_t>(t.dof);
    if (!ship.loading.free_modes[dof]) continue;  // a held mode has no response to spoil
    double worst = std::numeric_limits<double>::infinity(), worst_speed = 0.0, worst_omega = 0.0;
    double first_fn = std::numeric_limits<double>::infinity();
    std::size_t n_negative = 0, n_total = 0;
    for (std::size_t s = 0; s < coefficients.axes->n_speeds(); ++s)
      for (const EncounterCoefficients& e : coefficients.values[s]) {
        ++n_total;
        const double c = e.C(t.dof, t.dof);
        if (c > 0.0) continue;
        ++n_negative;
        first_fn = std::min(first_fn, coefficients.axes->speeds_ms[s] / sqrt_gl);
        if (c < worst) {
          worst = c;
          worst_speed = coefficients.axes->speeds_ms[s];
          worst_omega = e.omega_e;
        }
      }
    if (n_negative == 0) continue;
    diag.warning(fmt::format(
        "ch.5: the {} changes sign at speed: {:.4g} {} at Fn = {:.3f} (V = {:.3f} m/s, omega_e = {:.4f} rad/s) "
        "against {:.4g} {} at rest; the speed terms of the strip operator outweigh the hydrostatics at {} of "
        "{} encounter frequencies, from Fn = {:.3f}, and the responses there are not physical. Ordinary strip "
        "theory is meant for Froude numbers up to about 0.4 [R815 ch.5]",
        t.name, worst, t.unit, worst_speed / sqrt_gl, worst_speed, worst_omega, t.at_rest, t.unit, n_negative, n_total,
        first_fn));
  }
}

}  // namespace seastrip::ch05
