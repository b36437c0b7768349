// core/quadrature.cpp — Gauss–Legendre nodes and weights (see quadrature.hpp).
#include "core/quadrature.hpp"

#include <cmath>

#include "core/constants.hpp"

namespace seastrip {

GaussRule gauss_legendre(int n, double a, double b) {
  GaussRule r;
  if (n <= 0) return r;
  const auto un = static_cast<std::size_t>(n);
  r.x.assign(un, 0.0);
  r.w.assign(un, 0.0);
  const double half = 0.5 * (b - a), mid = 0.5 * (a + b);
  auto legendre = [n](double t, double& dp) {  // P_n(t) and P_n'(t) by the three-term recurrence
    double p0 = 1.0, p1 = t;
    for (int k = 2; k <= n; ++k) {
      const double p2 = ((2.0 * k - 1.0) * t * p1 - (k - 1.0) * p0) / k;
      p0 = p1;
      p1 = p2;
    }
    dp = n * (t * p1 - p0) / (t * t - 1.0);
    return p1;
  };
  for (int i = 0; i < n; ++i) {
    double t = std::cos(pi * (i + 0.75) / (n + 0.5));
    double dp = 0.0;
    for (int it = 0; it < 100; ++it) {
      const double dt = legendre(t, dp) / dp;
      t -= dt;
      if (std::fabs(dt) < 1e-16) break;
    }
    legendre(t, dp);
    const auto ii = static_cast<std::size_t>(n - 1 - i);  // t decreases with i: store ascending
    r.x[ii] = mid + half * t;
    r.w[ii] = half * 2.0 / ((1.0 - t * t) * dp * dp);
  }
  return r;
}

}  // namespace seastrip
