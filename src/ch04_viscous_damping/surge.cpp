// ch04_viscous_damping/surge.cpp — viscous surge damping from a still-water resistance curve
// [R815 ch.4.1; idea of Troost 1955; linearisation derived].
#include <algorithm>
#include <cmath>

#include "ch04_viscous_damping/ch04_viscous_damping.hpp"

namespace seastrip::ch04 {

std::pair<double, double> resistance_and_slope(const std::vector<std::pair<double, double>>& curve, double speed) {
  // The curve with (0, 0) added; R and dR/dV of the quadratic through the three points nearest
  // to V (exact for R = a + b V + c V^2; beyond the curve the last quadratic is extrapolated).
  std::vector<std::pair<double, double>> p;
  if (curve.empty() || curve.front().first > 0.0) p.emplace_back(0.0, 0.0);
  p.insert(p.end(), curve.begin(), curve.end());
  if (p.size() == 1) return {p[0].second, 0.0};
  if (p.size() == 2) {
    const double s = (p[1].second - p[0].second) / (p[1].first - p[0].first);
    return {p[0].second + s * (speed - p[0].first), s};
  }
  // first index of the 3-point window: the interval containing V, then the nearer neighbour
  std::size_t j = 0;
  while (j + 1 < p.size() && p[j + 1].first < speed) ++j;
  std::size_t i0 = 0;
  if (j == 0) {
    i0 = 0;
  } else if (j + 1 >= p.size() - 1) {
    i0 = p.size() - 3;
  } else {
    const double left = speed - p[j - 1].first, right = p[j + 2].first - speed;
    i0 = left <= right ? j - 1 : j;
  }
  i0 = std::min(i0, p.size() - 3);
  const double x0 = p[i0].first, x1 = p[i0 + 1].first, x2 = p[i0 + 2].first;
  const double y0 = p[i0].second, y1 = p[i0 + 1].second, y2 = p[i0 + 2].second;
  const double l0 = (speed - x1) * (speed - x2) / ((x0 - x1) * (x0 - x2));
  const double l1 = (speed - x0) * (speed - x2) / ((x1 - x0) * (x1 - x2));
  const double l2 = (speed - x0) * (speed - x1) / ((x2 - x0) * (x2 - x1));
  const double d0 = (2.0 * speed - x1 - x2) / ((x0 - x1) * (x0 - x2));
  const double d1 = (2.0 * speed - x0 - x2) / ((x1 - x0) * (x1 - x2));
  const double d2 = (2.0 * speed - x0 - x1) / ((x2 - x0) * (x2 - x1));
  return {y0 * l0 + y1 * l1 + y2 * l2, y0 * d0 + y1 * d1 + y2 * d2};
}

std::pair<double, double> ittc57_resistance_and_slope(const Fluid& fluid, double wetted_surface, double lpp,
                                                      double form_factor, double speed) {
  // R = 1/2 rho S V^2 (1 + k) C_F, C_F = 0.075/(log10 Re - 2)^2, Re = V L/nu (ITTC 1957).
  // dR/dV = 1/2 rho S (1 + k) V C_F [2 - 2/((log10 Re - 2) ln 10)]   [derived]
  if (speed <= 0.0) return {0.0, 0.0};
  const double re = speed * lpp / fluid.nu;
  const double q = std::log10(re) - 2.0;
  const double cf = 0.075 / (q * q);
  const double base = 0.5 * fluid.rho * wetted_surface * (1.0 + form_factor) * cf;
  return {base * speed * speed, base * speed * (2.0 - 2.0 / (q * std::log(10.0)))};
}

double empirical_form_factor(double cb, double lpp, double breadth, double draught) {
  // [R] 1 + k = 1.017 + 20 C_B/((L/B)^2 sqrt(B/T)), an empirical estimate attributed to Watanabe
  // (recalled, not verified against its source; see the manual). Gives k ~ 0.1-0.3 for merchant ships.
  return 0.017 + 20.0 * cb / ((lpp / breadth) * (lpp / breadth) * std::sqrt(breadth / draught));
}

SurgeDamping surge_damping(const RollHull& hull, const Options& options, double zg_above_base, double speed) {
  SurgeDamping s;
  s.speed_ms = speed;
  std::pair<double, double> rs;
  if (!options.resistance.empty()) {
    rs = resistance_and_slope(options.resistance, speed);
  } else {
    const double k = options.form_factor >= 0.0 ? options.form_factor
                                                : empirical_form_factor(hull.cb, hull.lpp, hull.breadth, hull.draught);
    rs = ittc57_resistance_and_slope(hull.fluid, hull.wetted_surface, hull.lpp, k, speed);
  }
  s.resistance = rs.first;
  s.n11 = speed > 0.0 ? std::max(0.0, rs.second) : 0.0;  // N11,visc = dR/dV; 0 at V = 0 [R815 4.1]
  // The resistance acts at the height of the centroid of the wetted surface, z_R [R815 4.1]:
  // X = -N11 (x' + (z_R - z_G) theta'), M = (z_R - z_G) X.
  s.lever = hull.z_wetted_centroid - zg_above_base;
  s.n15 = s.lever * s.n11;
  s.n55 = s.lever * s.lever * s.n11;
  return s;
}

}  // namespace seastrip::ch04
