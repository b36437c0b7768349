// Tests of ch.2: sectional geometry, integration rules and hydrostatics against analytic hulls.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <vector>

#include "ch02_ship/ch02_ship.hpp"
#include "core/constants.hpp"
#include "deck/parse.hpp"

using namespace seastrip;

namespace {

// Wigley III: y/(B/2) = (1 - zeta^2)(1 - xi^2)(1 + 0.2 xi^2), xi = 2x/L - 1, zeta = 1 - z/T.
constexpr double L = 3.0, B = 0.3, T = 0.1875;

double wigley_y(double xi, double zeta) { return 0.5 * B * (1 - zeta * zeta) * (1 - xi * xi) * (1 + 0.2 * xi * xi); }

std::vector<ch02::Section> wigley_sections(int n_stations, int n_waterlines) {
  std::vector<ch02::Section> s;
  for (int i = 0; i < n_stations; ++i) {
    const double x = L * i / (n_stations - 1);
    std::vector<ch02::Point2> pts;
    for (int j = 0; j < n_waterlines; ++j) {
      const double z = T * j / (n_waterlines - 1);
      pts.push_back({wigley_y(2 * x / L - 1, 1 - z / T), z});
    }
    s.push_back(ch02::section_geometry(x, pts, T));
  }
  return s;
}

// Analytic Wigley integrals (by hand):
//   int_{-1}^{1} (1-xi^2)(1+0.2 xi^2) dxi = 2 - 0.8*2/3 - 0.2*2/5 = 1.386666...
//   area of the section with half-breadth b at the waterline: (2/3) * 2b * T
//   centroid of the section 3/8 T below the waterline -> KB = 0.625 T
//   I_T = int (2/3) y_w^3 dx = (2/3)(B/2)^3 (L/2) int f^3 dxi, f = (1-xi^2)(1+0.2xi^2)
double poly_integral(int power) {
  // integrate f(xi)^power over [-1, 1] with 2000-point Gauss-free composite Simpson (exact to 1e-14)
  const int n = 20000;
  double s = 0;
  for (int i = 0; i <= n; ++i) {
    const double xi = -1 + 2.0 * i / n;
    const double f = std::pow((1 - xi * xi) * (1 + 0.2 * xi * xi), power);
    const double w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
    s += w * f;
  }
  return s * (2.0 / n) / 3.0;
}

}  // namespace

TEST_CASE("ch02: section geometry of a box and a triangle is exact") {
  // Rectangle 2b = 20 m, T = 5 m, offsets to the deck at 8 m: area 100 m^2, centroid 2.5 m.
  const auto box = ch02::section_geometry(0.0, {{0, 0}, {10, 0}, {10, 5}, {10, 8}}, 5.0);
  CHECK(box.area == doctest::Approx(100.0).epsilon(1e-14));
  CHECK(box.z_centroid == doctest::Approx(2.5).epsilon(1e-14));
  CHECK(box.breadth == doctest::Approx(20.0).epsilon(1e-14));
  CHECK(box.area_coefficient == doctest::Approx(1.0).epsilon(1e-14));
  // A flat bottom given by its first point only (y > 0 at the keel) is closed to the centre line.
  const auto flat = ch02::section_geometry(0.0, {{10, 0}, {10, 5}}, 5.0);
  CHECK(flat.area == doctest::Approx(100.0).epsilon(1e-14));
  // V-section: y = z, T = 2: area = 2 * (1/2 * 2 * 2) = 4, centroid at 2/3 T.
  const auto vee = ch02::section_geometry(0.0, {{0, 0}, {1, 1}, {2, 2}, {3, 3}}, 2.0);
  CHECK(vee.area == doctest::Approx(4.0).epsilon(1e-13));
  CHECK(vee.z_centroid == doctest::Approx(4.0 / 3.0).epsilon(1e-13));
  CHECK(vee.breadth == doctest::Approx(4.0).epsilon(1e-13));
}

TEST_CASE("ch02: quadratic rule is exact for a parabolic section") {
  // y = b (1 - zeta^2) on 11 waterlines: the rule interpolates quadratically -> exact.
  const auto s = wigley_sections(3, 11)[1];
  CHECK(s.area == doctest::Approx(2.0 / 3.0 * B * T).epsilon(1e-12));
  CHECK(s.z_centroid == doctest::Approx(0.625 * T).epsilon(1e-12));
}

TEST_CASE("ch02: uneven Simpson integrates quadratics exactly and converges at fourth order") {
  const std::vector<double> x{0.0, 0.3, 1.0, 1.2, 2.0, 2.9};  // odd number of intervals, uneven
  std::vector<double> f;
  for (double v : x) f.push_back(1 + v - 2 * v * v);
  const double b = 2.9;
  CHECK(ch02::integrate_along_length(x, f) == doctest::Approx(b + b * b / 2 - 2 * b * b * b / 3).epsilon(1e-13));
  // sin on [0, pi] with n and 2n even intervals: the error falls by about 2^4.
  auto err = [](int n) {
    std::vector<double> xs, fs;
    for (int i = 0; i <= n; ++i) {
      xs.push_back(3.141592653589793 * i / n);
      fs.push_back(std::sin(xs.back()));
    }
    return std::abs(ch02::integrate_along_length(xs, fs) - 2.0);
  };
  CHECK(err(10) / err(20) == doctest::Approx(16.0).epsilon(0.05));
}

TEST_CASE("ch02: Wigley III hydrostatics with 21 stations agree with the analytic hull to 1e-3") {
  const auto sections = wigley_sections(21, 11);
  const double kg = 0.170;
  const auto h = ch02::hydrostatics(sections, L, B, T, 1000.0, kg);
  const double i1 = poly_integral(1), i3 = poly_integral(3);
  const double volume = (2.0 / 3.0) * B * T * (L / 2) * i1;
  const double awp = B * (L / 2) * i1;
  const double it = (2.0 / 3.0) * std::pow(B / 2, 3) * (L / 2) * i3;
  // I_L about midship: int 2 y_w x^2 dx with x = (L/2) xi
  double il_int = 0;
  {
    const int n = 20000;
    for (int i = 0; i <= n; ++i) {
      const double xi = -1 + 2.0 * i / n;
      const double w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
      il_int += w * (1 - xi * xi) * (1 + 0.2 * xi * xi) * xi * xi;
    }
    il_int *= (2.0 / n) / 3.0;
  }
  const double il = B * std::pow(L / 2, 3) * il_int;
  // Relative tolerance 1e-3 (the requirement for 21 stations); the rule does better.
  const double tol = 1e-3;
  CHECK(volume == doctest::Approx(0.078).epsilon(1e-12));  // the published model volume
  CHECK(h.volume == doctest::Approx(volume).epsilon(tol));
  CHECK(h.waterplane_area == doctest::Approx(awp).epsilon(tol));
  CHECK(h.kb == doctest::Approx(0.625 * T).epsilon(tol));
  CHECK(h.lcb == doctest::Approx(L / 2).epsilon(1e-12));
  CHECK(h.lcf == doctest::Approx(L / 2).epsilon(1e-12));
  CHECK(h.bm_t == doctest::Approx(it / volume).epsilon(tol));
  CHECK(h.bm_l == doctest::Approx(il / volume).epsilon(tol));
  CHECK(h.gm_t == doctest::Approx(0.625 * T + it / volume - kg).epsilon(tol));
  CHECK(h.cb == doctest::Approx(volume / (L * B * T)).epsilon(tol));
  CHECK(h.cb == doctest::Approx(0.4622).epsilon(1e-3));  // Journee 1992
  CHECK(h.cm == doctest::Approx(2.0 / 3.0).epsilon(1e-12));
  CHECK(h.cwp == doctest::Approx(awp / (L * B)).epsilon(tol));
  CHECK(h.cp == doctest::Approx(volume / (2.0 / 3.0 * B * T * L)).epsilon(tol));
}

TEST_CASE("ch02: box barge hydrostatics are exact") {
  std::vector<ch02::Section> s;
  for (int i = 0; i <= 20; ++i) s.push_back(ch02::section_geometry(5.0 * i, {{0, 0}, {10, 0}, {10, 5}}, 5.0));
  const auto h = ch02::hydrostatics(s, 100.0, 20.0, 5.0, 1025.0, 6.0);
  CHECK(h.volume == doctest::Approx(10000.0).epsilon(1e-13));
  CHECK(h.kb == doctest::Approx(2.5).epsilon(1e-13));
  CHECK(h.bm_t == doctest::Approx(20.0 * 20.0 / (12.0 * 5.0)).epsilon(1e-12));
  CHECK(h.bm_l == doctest::Approx(100.0 * 100.0 / (12.0 * 5.0)).epsilon(1e-12));
  CHECK(h.cb == doctest::Approx(1.0).epsilon(1e-13));
  CHECK(h.gm_t == doctest::Approx(2.5 + 400.0 / 60.0 - 6.0).epsilon(1e-12));
}

TEST_CASE("ch02: dispersion relation and encounter frequency") {
  const double g = 9.81;
  for (double omega : {0.2, 0.5, 1.0, 2.0}) {
    CHECK(ch02::wave_number(omega, g, INFINITY) == doctest::Approx(omega * omega / g).epsilon(1e-15));
    for (double h : {1.0, 10.0, 100.0}) {
      const double k = ch02::wave_number(omega, g, h);
      CHECK(std::abs(g * k * std::tanh(k * h) - omega * omega) < 1e-12 * omega * omega);
      CHECK(ch02::wave_frequency(k, g, h) == doctest::Approx(omega).epsilon(1e-13));
    }
  }
  // shallow water limit omega -> k sqrt(g h)
  const double k = ch02::wave_number(0.01, g, 2.0);
  CHECK(0.01 / k == doctest::Approx(std::sqrt(g * 2.0)).epsilon(1e-4));
  const double k1 = 1.0 / g;
  CHECK(ch02::encounter_frequency(1.0, k1, 5.0, pi / 2) == doctest::Approx(1.0).epsilon(1e-15));
  CHECK(ch02::encounter_frequency(1.0, k1, 5.0, pi) == doctest::Approx(1.0 + k1 * 5.0).epsilon(1e-15));
  CHECK(ch02::encounter_frequency(1.0, k1, 5.0, 0.0) == doctest::Approx(1.0 - k1 * 5.0).epsilon(1e-15));
}

TEST_CASE("ch02: the wigley3 deck reproduces the analytic hydrostatics to 1e-3") {
  Diagnostics diag;
  const auto deck = deck::read_deck((std::filesystem::path(SEASTRIP_SOURCE_DIR) / "decks/wigley3/wigley3.dat").string(),
                                    diag);
  REQUIRE(diag.n_errors() == 0);
  const auto ship = ch02::build_ship(deck, diag);
  const auto exact = ch02::hydrostatics(wigley_sections(201, 11), L, B, T, 1000.0, 0.170);
  const auto& h = ship.hydrostatics;
  // The deck's offsets are rounded to 1e-5 m (3e-5 of B/2): well inside 1e-3.
  CHECK(h.volume == doctest::Approx(exact.volume).epsilon(1e-3));
  CHECK(h.kb == doctest::Approx(exact.kb).epsilon(1e-3));
  CHECK(h.bm_t == doctest::Approx(exact.bm_t).epsilon(1e-3));
  CHECK(h.bm_l == doctest::Approx(exact.bm_l).epsilon(1e-3));
  CHECK(h.gm_t < 0.0);  // as the model: roll restrained
  CHECK_FALSE(ship.loading.free_modes[3]);
  CHECK(ship.loading.mass == doctest::Approx(78.0).epsilon(1e-3));
  // mass matrix: diagonal, I_yy = m k_yy^2
  CHECK(ship.loading.mass_matrix(4, 4) == doctest::Approx(ship.loading.mass * 0.75 * 0.75).epsilon(1e-14));
}
