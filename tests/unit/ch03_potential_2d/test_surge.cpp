// Tests of the surge 2-D terms (R815 ch.3.1): Sargent-Kaplan added mass, Kaplan-Jacobs damping,
// and the report's alternative, the longitudinal Lewis section.
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "ch03_potential_2d/multipole.hpp"
#include "ch03_potential_2d/surge.hpp"
#include "core/constants.hpp"

using namespace seastrip;

TEST_CASE("ch03: surge added-mass factor of the prolate spheroid (Lamb, Sargent & Kaplan 1974)") {
  // alpha(L/B = 5) = 0.059 (Lamb's table: 0.059 for a/b = 5); alpha -> 0.5 for a sphere (L/B -> 1).
  CHECK(ch03::surge_added_mass_factor(5.0, 1.0) == doctest::Approx(0.059).epsilon(0.01));
  CHECK(ch03::surge_added_mass_factor(1.0001, 1.0) == doctest::Approx(0.5).epsilon(1e-3));
  CHECK(ch03::surge_added_mass_factor(10.0, 1.0) < ch03::surge_added_mass_factor(5.0, 1.0));
}

TEST_CASE("ch03: surge added mass integrates to alpha rho nabla and damping vanishes in long waves") {
  // Wigley-like areas A(x) = A_M (1 - xi^2), 41 stations.
  const double L = 100, B = 12, T = 5, rho = 1025, g = 9.81;
  std::vector<double> x, area, breadth, draught, sigma;
  for (int i = 0; i <= 40; ++i) {
    const double xx = L * i / 40.0, xi = 2 * xx / L - 1;
    x.push_back(xx);
    area.push_back(2.0 / 3.0 * B * T * (1 - xi * xi));
    breadth.push_back(B * (1 - xi * xi));
    draught.push_back(T);
    sigma.push_back(2.0 / 3.0);
  }
  const double volume = 2.0 / 3.0 * B * T * (2.0 / 3.0) * L;
  const auto m = ch03::surge_added_mass(x, area, L, B, volume, rho);
  double total = 0;
  for (std::size_t i = 1; i < x.size(); ++i) total += 0.5 * (m[i] + m[i - 1]) * (x[i] - x[i - 1]);
  CHECK(total == doctest::Approx(ch03::surge_added_mass_factor(L, B) * rho * volume).epsilon(1e-12));
  // weights integrate to one
  const auto w = ch03::surge_distribution(x, area);
  double wsum = 0;
  for (std::size_t i = 1; i < x.size(); ++i) wsum += 0.5 * (w[i] + w[i - 1]) * (x[i] - x[i - 1]);
  CHECK(wsum == doctest::Approx(1.0).epsilon(1e-12));
  // Kaplan-Jacobs: N11' >= 0, proportional to omega as omega -> 0 (the integral tends to D_s N/(N+1)).
  const auto n_lo = ch03::surge_damping(x, breadth, draught, sigma, 0.01, rho, g);
  const auto n_lo2 = ch03::surge_damping(x, breadth, draught, sigma, 0.02, rho, g);
  for (std::size_t i = 0; i < x.size(); ++i) {
    CHECK(n_lo[i] >= 0.0);
    if (n_lo[i] > 0) CHECK(n_lo2[i] / n_lo[i] == doctest::Approx(2.0).epsilon(1e-3));
  }
}

TEST_CASE("ch03: surge by the longitudinal Lewis section (report's alternative)") {
  const double L = 100, B = 12, T = 5, cb = 0.6, rho = 1025, g = 9.81;
  const double omega = 0.8;
  const auto t = ch03::surge_longitudinal_lewis(L, B, T, cb, omega, rho, g);
  // It is B times the sway coefficients of the Lewis form (L, T, C_B L T): check that identity and
  // the energy balance it inherits (N22* = rho g^2 A^2/omega^3 per unit breadth).
  const auto f = ch03::lewis_form(L, T, cb * L * T);
  const auto h = ch03::solve_section(f, omega, rho, g);
  CHECK(t.added_mass == doctest::Approx(B * h.sway.added_mass).epsilon(1e-14));
  CHECK(t.damping == doctest::Approx(B * h.sway.damping).epsilon(1e-14));
  const double ratio = h.sway.wave_amplitude_ratio;
  CHECK(h.sway.damping == doctest::Approx(rho * g * g * ratio * ratio / std::pow(omega, 3)).epsilon(1e-5));
  CHECK(t.added_mass > 0.0);
  CHECK(t.damping > 0.0);
  // Magnitude: a flat profile (L/T = 20) gives a surge added mass of the order of the spheroid value
  // (within a factor 3 either way; the two methods are different idealisations).
  const double sk = ch03::surge_added_mass_factor(L, B) * rho * cb * L * B * T;
  MESSAGE("surge added mass: longitudinal Lewis " << t.added_mass << " kg, Sargent-Kaplan " << sk << " kg");
  CHECK(t.added_mass / sk > 1.0 / 3.0);
  CHECK(t.added_mass / sk < 3.0);
}
