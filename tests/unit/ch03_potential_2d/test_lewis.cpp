// Tests of the Lewis transformation (R815 ch.3 introduction).
#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <string>

#include "ch03_potential_2d/lewis.hpp"
#include "core/constants.hpp"

using namespace seastrip;
using namespace seastrip::ch03;

namespace {
/// Breadth, draught and area of the mapped contour, measured on the contour itself.
struct Measured {
  double breadth, draught, area;
};
Measured measure(const LewisForm& f) {
  const int n = 4000;  // Simpson on theta in [0, pi/2]: area = 2 int x dy
  double area = 0;
  for (int i = 0; i <= n; ++i) {
    const double t = 0.5 * pi * i / n;
    const double dy = -f.scale * ((1 - f.a1) * std::sin(t) + 3 * f.a3 * std::sin(3 * t));
    const double w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
    area += w * lewis_contour(f, t).x * (-dy);
  }
  area *= 2 * (0.5 * pi / n) / 3;
  return {2 * lewis_contour(f, 0.5 * pi).x, lewis_contour(f, 0.0).y, area};
}
}  // namespace

TEST_CASE("ch03: Lewis semicircle has a1 = a3 = 0") {
  const auto f = lewis_form(2.0, 1.0, pi / 2);  // radius 1
  CHECK(std::abs(f.a1) < 1e-14);
  CHECK(std::abs(f.a3) < 1e-14);
  CHECK(f.scale == doctest::Approx(1.0).epsilon(1e-14));
  CHECK(f.kind == LewisKind::conventional);
}

TEST_CASE("ch03: Lewis coefficients of the check points of the theory note (check 1)") {
  // (H0, sigma) -> (a1, a3), to the 4 printed digits of the check values (Journee 1988 relations).
  struct Row {
    double h0, sigma, a1, a3;
  };
  for (const Row r : {Row{1.0, 1.0, 0.0, -0.1404}, Row{0.6, 0.8, -0.2478, -0.0087}, Row{1.6, 0.95, 0.2076, -0.1005}}) {
    const double D = 1.0, Bs = 2 * r.h0 * D;
    const auto f = lewis_form(Bs, D, r.sigma * Bs * D);
    CHECK(std::abs(f.a3 - r.a3) < 6e-5);
    CHECK(std::abs(f.a1 - r.a1) < 6e-5);
  }
}

TEST_CASE("ch03: Lewis contour reproduces breadth, draught and area") {
  for (double h0 : {0.3, 0.8, 1.0, 1.7, 3.0}) {
    for (double frac : {0.05, 0.3, 0.6, 0.95}) {
      const auto b = sigma_bounds(h0);
      const double sigma = b.re_entrant + frac * (b.looped - b.re_entrant);
      const double D = 2.0, Bs = 2 * h0 * D;
      const auto f = lewis_form(Bs, D, sigma * Bs * D);
      REQUIRE(f.clip == LewisClip::none);
      const auto m = measure(f);
      CHECK(m.breadth == doctest::Approx(Bs).epsilon(1e-12));
      CHECK(m.draught == doctest::Approx(D).epsilon(1e-12));
      CHECK(m.area == doctest::Approx(sigma * Bs * D).epsilon(1e-9));
      CHECK(lewis_area(f) == doctest::Approx(sigma * Bs * D).epsilon(1e-12));
    }
  }
}

TEST_CASE("ch03: Lewis bounds: the boundary lines satisfy their conditions, clipping keeps sigma inside") {
  for (double h0 : {0.4, 0.9, 1.3, 2.5}) {
    const auto b = sigma_bounds(h0);
    const double D = 1.0, Bs = 2 * h0 * D;
    // re-entrant line: 3 a3 = 1 + a1 (H0 < 1) or 3 a3 = 1 - a1 (H0 > 1)
    auto at = [&](double sigma) { return lewis_form(Bs, D, sigma * Bs * D); };
    const auto fr = at(b.re_entrant * (1 + 1e-4));
    if (h0 < 1) CHECK(3 * fr.a3 == doctest::Approx(1 + fr.a1).epsilon(1e-3));
    else CHECK(3 * fr.a3 == doctest::Approx(1 - fr.a1).epsilon(1e-3));
    const auto fb = at(b.bulbous);
    if (b.bulbous < b.looped) CHECK(std::abs(1 + fb.a1 + 9 * fb.a3) < 1e-9);
    const auto ft = at(b.tunnelled);
    if (b.tunnelled < b.looped) CHECK(std::abs(1 - ft.a1 + 9 * ft.a3) < 1e-9);
    const auto fl = at(b.looped * (1 - 1e-9));
    CHECK(fl.a3 == doctest::Approx(-1.0 / 3.0).epsilon(1e-4));
    // clipping
    const auto low = at(0.5 * b.re_entrant);
    CHECK(low.clip == LewisClip::re_entrant);
    CHECK(low.sigma > b.re_entrant);
    CHECK(low.sigma_input == doctest::Approx(0.5 * b.re_entrant).epsilon(1e-14));
    const auto high = at(1.05 * b.looped);
    CHECK(high.clip == LewisClip::looped);
    CHECK(high.sigma < b.looped);
  }
  // classification: a rectangle H0 = 2 (sigma 1) lies above the tunnelled line
  CHECK(lewis_form(4.0, 1.0, 4.0).kind == LewisKind::tunnelled);
  CHECK(lewis_form(1.0, 1.0, 0.99).kind == LewisKind::bulbous);  // H0 = 0.5, sigma 0.99
}

TEST_CASE("ch03: Lewis guards for very thin and very flat sections and degenerate sections") {
  const auto thin = lewis_form(0.001, 1.0, 0.0008);
  CHECK(thin.clip == LewisClip::thin);
  CHECK(thin.breadth == doctest::Approx(0.02).epsilon(1e-12));
  CHECK(std::isfinite(thin.a1));
  const auto flat = lewis_form(10.0, 0.01, 0.09);
  CHECK(flat.clip == LewisClip::flat);
  CHECK(flat.draught == doctest::Approx(0.05).epsilon(1e-12));
  CHECK(lewis_form(0.0, 1.0, 0.0).is_degenerate());
  CHECK(lewis_form(1.0, 1.0, 0.0).is_degenerate());
}

TEST_CASE("ch03: Lewis reference row (section 'faust', B = 32.26 m, T = 9.5 m)") {
  // Third-party regression values of the classic relations (tests/data/lewis_and_simplified_ikeda_checks.csv).
  std::ifstream f(std::string(SEASTRIP_TEST_DATA) + "/lewis_and_simplified_ikeda_checks.csv");
  REQUIRE(f.good());
  double a1 = 0, a3 = 0, m = 0, area = 0;
  std::string line;
  while (std::getline(f, line)) {
    if (line.rfind("lewis_faust", 0) != 0) continue;
    const auto q = line.rfind(',');
    const double v = std::stod(line.substr(q + 1));
    if (line.find(",a1,") != std::string::npos) a1 = v;
    if (line.find(",a3,") != std::string::npos) a3 = v;
    if (line.find(",a0_M,") != std::string::npos) m = v;
    if (line.find(",section_area_m2,") != std::string::npos) area = v;
  }
  REQUIRE(area > 0);
  const auto lf = lewis_form(32.26, 9.5, area);
  // printed to 4 decimals: half a unit in the last digit
  CHECK(std::abs(lf.a1 - a1) < 5e-5 + 1e-9);
  CHECK(std::abs(lf.a3 - a3) < 5e-5 + 1e-9);
  CHECK(std::abs(lf.scale - m) < 5e-5 + 1e-9);
}
