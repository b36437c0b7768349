// ch04_viscous_damping/decay.cpp — analysis of free-rolling (decay) tests [R815 ch.4.2.2].
#include <cmath>
#include <numbers>

#include "ch04_viscous_damping/ch04_viscous_damping.hpp"
#include "core/error.hpp"

namespace seastrip::ch04 {

std::vector<std::pair<double, double>> extinction_from_extremes(const std::vector<double>& extremes) {
  // Per half cycle: delta_i = ln(|phi_i|/|phi_i+1|); kappa_i = delta_i/sqrt(pi^2 + delta_i^2) (exact for
  // linear damping, -> delta/pi for small damping); mean amplitude phi_bar_i = (|phi_i| + |phi_i+1|)/2.
  std::vector<std::pair<double, double>> out;
  for (std::size_t i = 0; i + 1 < extremes.size(); ++i) {
    const double a = std::abs(extremes[i]), b = std::abs(extremes[i + 1]);
    if (a <= 0.0 || b <= 0.0) break;
    const double delta = std::log(a / b);
    out.emplace_back(0.5 * (a + b), delta / std::sqrt(std::numbers::pi * std::numbers::pi + delta * delta));
  }
  return out;
}

ExtinctionFit fit_extinction(const std::vector<std::pair<double, double>>& points) {
  // Least squares kappa = kappa1 + kappa2 phi_bar [R815 ch.4.2.2]; one point: kappa2 = 0.
  ExtinctionFit fit;
  if (points.empty()) return fit;
  const double n = static_cast<double>(points.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (const auto& [x, y] : points) {
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  const double det = n * sxx - sx * sx;
  if (points.size() < 2 || std::abs(det) <= 1e-14 * n * sxx) {
    fit.kappa1 = sy / n;
    return fit;
  }
  fit.kappa2 = (n * sxy - sx * sy) / det;
  fit.kappa1 = (sy - fit.kappa2 * sx) / n;
  return fit;
}

double QuadraticRollDamping::equivalent(double omega, double phi_a) const {
  // b44,eq = b1 + (8/(3 pi)) omega phi_a b2: equal energy dissipated per cycle [R815 ch.4.2.1]
  return b1 + 8.0 / (3.0 * std::numbers::pi) * omega * phi_a * b2;
}

QuadraticRollDamping decay_damping(const ExtinctionFit& fit, double inertia, double omega0) {
  // kappa_eq(phi_a) = b44,eq(omega0, phi_a)/(2 (I + a) omega0) = kappa1 + kappa2 phi_a gives
  // b1 = 2 kappa1 (I + a) omega0 and b2 = (3 pi/8) 2 kappa2 (I + a) [derived, R815 ch.4.2.2].
  QuadraticRollDamping q;
  q.b1 = 2.0 * fit.kappa1 * inertia * omega0;
  q.b2 = 3.0 * std::numbers::pi / 8.0 * 2.0 * fit.kappa2 * inertia;
  return q;
}

}  // namespace seastrip::ch04
