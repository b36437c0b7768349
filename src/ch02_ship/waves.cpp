// ch02_ship/waves.cpp — dispersion relation and encounter frequency [R815 ch.2.2].
#include <cmath>
#include <limits>
#include <utility>

#include "ch02_ship/ch02_ship.hpp"

namespace seastrip::ch02 {

double wave_number(double omega, double g, double depth) {
  const double k_deep = omega * omega / g;
  if (!std::isfinite(depth) || k_deep * depth > 20.0) return k_deep;  // tanh(kh) = 1 to 1e-17
  // Solve omega^2 = g k tanh(k h) by Newton on f(k) = g k tanh(kh) - omega^2, starting from an
  // explicit approximation that is within a few per cent everywhere (Eckart 1952 style).
  const double k0h = k_deep * depth;
  double kh = k0h / std::sqrt(std::tanh(k0h));
  for (int it = 0; it < 50; ++it) {
    const double t = std::tanh(kh);
    const double f = kh * t - k0h;
    const double df = t + kh * (1.0 - t * t);
    const double step = f / df;
    kh -= step;
    if (std::abs(step) < 1e-15 * kh) break;
  }
  return kh / depth;
}

double wave_frequency(double k, double g, double depth) {
  if (!std::isfinite(depth)) return std::sqrt(g * k);
  return std::sqrt(g * k * std::tanh(k * depth));
}

double encounter_frequency(double omega, double k, double speed, double heading_rad) {
  return omega - k * speed * std::cos(heading_rad);
}

SharedAxes make_axes(const Ship& ship, const Conditions& conditions) {
  Axes a;
  a.speeds_ms = conditions.speeds.speeds_ms;
  for (double v : a.speeds_ms) a.froude.push_back(v / std::sqrt(ship.g * ship.lpp));
  a.headings_rad = conditions.headings.headings_rad;
  a.omegas = conditions.frequencies.omegas;
  for (double w : a.omegas) a.wave_numbers.push_back(wave_number(w, ship.g, conditions.water_depth));
  a.omega_e.reserve(a.size());
  for (double v : a.speeds_ms)
    for (double mu : a.headings_rad)
      for (std::size_t j = 0; j < a.n_frequencies(); ++j)
        a.omega_e.push_back(encounter_frequency(a.omegas[j], a.wave_numbers[j], v, mu));
  return Axes::share(std::move(a));
}

}  // namespace seastrip::ch02
