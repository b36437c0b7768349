// ch03_potential_2d/surge.cpp — surge added mass and damping per section [R815 ch.3.1]; the
// methods, sources and choices are in surge.hpp and manual/ch03_potential_coefficients.md.
#include "ch03_potential_2d/surge.hpp"

#include "ch02_ship/ch02_ship.hpp"
#include "ch03_potential_2d/multipole.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace seastrip::ch03 {

double surge_added_mass_factor(double length, double breadth) {
  // R815 ch.3.1 (Sargent & Kaplan 1974, after Lamb): e = sqrt(1 - (B/L)^2),
  // beta = ((1 - e^2)/e^3) [ln((1 + e)/(1 - e)) - 2e], alpha = beta/(2 - beta).
  const double r = breadth / length;
  const double e = std::sqrt(std::max(0.0, 1.0 - r * r));  // called e in [R815 3.1]
  if (e < 1e-4) return 0.5;                                // sphere limit: alpha = 1/2
  const double beta = (1.0 - e * e) / (e * e * e) * (std::log((1.0 + e) / (1.0 - e)) - 2.0 * e);
  return beta / (2.0 - beta);
}

std::vector<double> station_derivative(const std::vector<double>& x, const std::vector<double>& f) {
  const std::size_t n = x.size();
  std::vector<double> d(n, 0.0);
  if (n < 2) return d;
  if (n == 2) {
    d[0] = d[1] = (f[1] - f[0]) / (x[1] - x[0]);
    return d;
  }
  // Derivative of the Lagrange quadratic through (x0, x1, x2) at t.
  auto quad_slope = [&](std::size_t i0, double t) {
    const double x0 = x[i0], x1 = x[i0 + 1], x2 = x[i0 + 2];
    return f[i0] * ((t - x1) + (t - x2)) / ((x0 - x1) * (x0 - x2)) +
           f[i0 + 1] * ((t - x0) + (t - x2)) / ((x1 - x0) * (x1 - x2)) +
           f[i0 + 2] * ((t - x0) + (t - x1)) / ((x2 - x0) * (x2 - x1));
  };
  d[0] = quad_slope(0, x[0]);
  for (std::size_t i = 1; i + 1 < n; ++i) d[i] = quad_slope(i - 1, x[i]);
  d[n - 1] = quad_slope(n - 3, x[n - 1]);
  return d;
}

namespace {
// Trapezoid integral of |g| over the stations: |dA/dx| has kinks where the area curve peaks, so
// a low-order rule is the honest one here; it only normalises the distribution.
double trapezoid(const std::vector<double>& x, const std::vector<double>& g) {
  double s = 0.0;
  for (std::size_t i = 1; i < x.size(); ++i) s += 0.5 * (g[i] + g[i - 1]) * (x[i] - x[i - 1]);
  return s;
}

/// Weight of station i in ch02::integrate_along_length (the rule ch.5 integrates with).
double length_weight(const std::vector<double>& x, std::size_t i) {
  std::vector<double> e(x.size(), 0.0);
  e[i] = 1.0;
  return ch02::integrate_along_length(x, e);
}
}  // namespace

std::vector<double> surge_distribution(const std::vector<double>& x, const std::vector<double>& area) {
  const std::size_t n = x.size();
  std::vector<double> w(n, 0.0);
  if (n < 2) return w;
  std::vector<double> slope = station_derivative(x, area);
  for (double& s : slope) s = std::abs(s);
  // The area curve jumps from 0 to A_s(x_A) at the aft end and from A_s(x_F) to 0 at the fore
  // end (transom, full-ended barge): |dA_s/dx| has delta functions of weight A_s there, so that
  // int |dA_s/dx| dx over the whole ship is 2 A_M for every hull shape (issue 16 item 2). A
  // delta is lumped on its end station as A_end / W_end, with W_end the station's weight in the
  // length rule of ch.5 (ch02::integrate_along_length), which then integrates it exactly.
  const double a_aft = std::max(0.0, area.front()), a_fore = std::max(0.0, area.back());
  const double norm = trapezoid(x, slope) + a_aft + a_fore;  // int |dA_s/dx| dx incl. the ends
  if (!(norm > 0.0)) return w;
  for (std::size_t i = 0; i < n; ++i) w[i] = slope[i] / norm;
  w.front() += a_aft / (norm * length_weight(x, 0));
  w.back() += a_fore / (norm * length_weight(x, n - 1));
  return w;
}

std::vector<double> surge_added_mass(const std::vector<double>& x, const std::vector<double>& area, double length,
                                     double breadth, double volume, double rho) {
  const double m11 = surge_added_mass_factor(length, breadth) * rho * volume;  // called M11 in [R815 3.1]
  std::vector<double> m = surge_distribution(x, area);
  for (double& v : m) v *= m11;  // M11'(x) [R815 3.1]
  return m;
}

SurgeTotals surge_longitudinal_lewis(double lpp, double breadth, double draught, double cb, double omega, double rho,
                                     double g) {
  // R815 ch.3.1, alternative: the longitudinal profile (breadth L_pp, draught T, area C_B L_pp T)
  // as a swaying Lewis section (ch.3.2, Tasai 1961); coefficients per unit breadth times B.
  const LewisForm f = lewis_form(lpp, draught, cb * lpp * draught);
  const SectionHydrodynamics h = solve_section(f, omega, rho, g);
  return SurgeTotals{breadth * h.sway.added_mass, breadth * h.sway.damping};
}

std::vector<double> surge_damping(const std::vector<double>& x, const std::vector<double>& breadth,
                                  const std::vector<double>& draught, const std::vector<double>& sigma, double omega,
                                  double rho, double g) {
  // 16-point Gauss-Legendre on t = |z|/D_s in (0, 1).
  static constexpr std::array<double, 8> gx{0.0950125098376374, 0.2816035507792589, 0.4580167776572274,
                                            0.6178762444026438, 0.7554044083550030, 0.8656312023878318,
                                            0.9445750230732326, 0.9894009349916499};
  static constexpr std::array<double, 8> gw{0.1894506104550685, 0.1826034150449236, 0.1691565193950025,
                                            0.1495959888165767, 0.1246289712555339, 0.0951585116824928,
                                            0.0622535239386479, 0.0271524594117541};
  const std::vector<double> db = station_derivative(x, breadth);
  const double k = omega * omega / g;  // deep-water wave number of the radiated waves
  std::vector<double> n11(x.size(), 0.0);
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double d = draught[i];
    if (d <= 0.0 || breadth[i] <= 0.0) continue;
    const double s = std::clamp(sigma[i], 0.0, 0.98);
    const double p = s / (1.0 - s);  // called N in [R815 3.1]: y_b = (B_s/2)(1 - (|z|/D_s)^N)
    double integral = 0.0;           // int_{-D}^0 (1 - (|z|/D)^N) e^{kz} dz
    for (std::size_t j = 0; j < gx.size(); ++j) {
      for (const double sign : {-1.0, 1.0}) {
        const double t = 0.5 * (1.0 + sign * gx[j]);
        integral += 0.5 * gw[j] * d * (1.0 - std::pow(t, p)) * std::exp(-k * d * t);
      }
    }
    n11[i] = rho * omega * db[i] * db[i] * integral * integral;  // N11'(x) [R815 3.1; Kaplan & Jacobs 1960]
    // An end section of breadth B_s > 0 (transom, full end) is a jump of the breadth, which the
    // per-metre thin-ship term cannot carry (its (dB/dx)^2 would be a squared delta). The end face
    // is taken as a 2-D piston wavemaker (Havelock 1929) of breadth B_s with the same Haskind
    // profile: N11,end = 2 rho omega B_s [int (1 - (|z|/D)^N) e^{kz} dz]^2 (deep water; waves
    // radiated ahead of / behind the face only; no 3-D spreading), lumped on the end station as
    // N11,end / W_end (issue 16 item 2).
    if (x.size() >= 2 && (i == 0 || i + 1 == x.size()))
      n11[i] += 2.0 * rho * omega * breadth[i] * integral * integral / length_weight(x, i);
  }
  return n11;
}

}  // namespace seastrip::ch03
