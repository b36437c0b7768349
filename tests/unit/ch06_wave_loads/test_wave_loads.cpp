// ch06: wave exciting loads by the relative-motion concept [R815 ch.6].
#include <doctest/doctest.h>

#include <cmath>

#include "../ch05_hydromechanics/hull_fixture.hpp"
#include "ch06_wave_loads/ch06_wave_loads.hpp"
#include "core/constants.hpp"
#include "core/dof.hpp"

using namespace seastrip;

namespace {
struct Run {
  test::Case c;
  ch05::ShipCoefficients co;
  ch06::WaveLoads wl;
};
Run run(const std::string& deck, ch06::Options o = {}) {
  Run r{test::make_case(deck), {}, {}};
  Diagnostics diag;
  r.co = ch05::ship_coefficients(r.c.ship, r.c.lewis, test::table_for(r.c), r.c.conditions, {}, diag);
  r.wl = ch06::wave_loads(r.c.ship, r.c.lewis, r.c.conditions, r.co, o);
  return r;
}
}  // namespace

TEST_CASE("ch06: long waves at zero speed give the hydrostatic heave force rho g A_w") {
  // Z_w/(rho g A_w) = 1 - k (nabla + a33/rho)/A_w - O((kL)^2): the relative-motion diffraction term
  // -omega^2 a33 vanishes only slowly because a33 ~ ln(omega) (at lambda = 50 L it is still 4 %).
  // lambda = 1000 L: k T = 3e-4, k a33/(rho A_w) ~ 3e-3, (kL)^2/24 ~ 2e-6, so 1 % is safe.
  const auto r = run(test::box_deck(100, 20, 5, 21, "KG 5\nHEADINGS 180 90\nLAMBDA_L 1000\n"));
  const double zs = r.c.ship.rho * r.c.ship.g * r.c.ship.hydrostatics.waterplane_area;
  for (std::size_t h = 0; h < 2; ++h) {
    CHECK(std::abs(r.wl.at(0, h, 0)(idx(Dof::heave))) / zs == doctest::Approx(1.0).epsilon(0.01));
  }
}

TEST_CASE("ch06: head seas give exactly no lateral loads, beam seas no pitch on a symmetric hull") {
  const auto r = run(
      test::wigley_deck(3, 0.3, 0.1875, "KG 0.17\nSPEEDS FROUDE 0 0.3\nHEADINGS 180 0 90\nLAMBDA_L 0.5 1 2\n"));
  const double zs = r.c.ship.rho * r.c.ship.g * r.c.ship.hydrostatics.waterplane_area;
  for (std::size_t s = 0; s < 2; ++s)
    for (std::size_t w = 0; w < 3; ++w) {
      for (std::size_t h = 0; h < 2; ++h) {
        const auto& F = r.wl.at(s, h, w);
        // sin(pi) = 1.2e-16 is the only source: 1e-12 of rho g A_w (L for moments) is round-off.
        CHECK(std::abs(F(idx(Dof::sway))) <= 1e-12 * zs);
        CHECK(std::abs(F(idx(Dof::roll))) <= 1e-12 * zs * 3.0);
        CHECK(std::abs(F(idx(Dof::yaw))) <= 1e-12 * zs * 3.0);
      }
      if (s == 0) {  // beam seas, zero speed, G at midship of a fore-aft symmetric hull
        const auto& F = r.wl.at(0, 2, w);
        CHECK(std::abs(F(idx(Dof::pitch))) <= 1e-9 * zs * 3.0);
        CHECK(std::abs(F(idx(Dof::surge))) <= 1e-9 * zs);
      }
    }
}

TEST_CASE("ch06: mirrored headings mu and 180 - mu give the same heave force at zero speed") {
  const auto r = run(test::wigley_deck(3, 0.3, 0.1875, "KG 0.17\nHEADINGS 30 150 60 120\nLAMBDA_L 0.5 1 2\n"));
  for (std::size_t w = 0; w < 3; ++w)
    for (std::size_t h = 0; h < 4; h += 2) {
      const auto& a = r.wl.at(0, h, w);
      const auto& b = r.wl.at(0, h + 1, w);
      for (Dof d : {Dof::heave, Dof::roll, Dof::sway})
        CHECK(std::abs(a(idx(d))) == doctest::Approx(std::abs(b(idx(d)))).epsilon(1e-9));
      CHECK(std::abs(a(idx(Dof::surge))) == doctest::Approx(std::abs(b(idx(Dof::surge)))).epsilon(1e-9));
    }
}

TEST_CASE("ch06: contour and area forms of the heave Froude-Krylov force agree") {
  // Z_FK' = rho g [2 y_w - k int sinh-type ...]: the area-mean vertical acceleration is defined as
  // (Z_FK' - rho g 2 y_w)/(rho A_s), so contour and area integrals must be consistent to the
  // quadrature error (24-point Gauss on a smooth contour: ~1e-12).
  const auto f = ch03::lewis_form(10.0, 5.0, 0.8 * 50.0);
  const double A = ch03::lewis_area(f);
  for (double k : {0.01, 0.1, 0.5, 1.0}) {
    for (double mu : {pi, 2.0, pi / 2}) {
      const auto e = ch06::section_excitation(f, k, std::sqrt(9.81 * k), mu, INFINITY, 1025.0, 9.81, {});
      const std::complex<double> rhs = 1025.0 * 9.81 * 2.0 * 5.0 *
                                           (std::sin(k * 5.0 * std::sin(mu)) / (k * 5.0 * std::sin(mu))) +
                                       1025.0 * A * e.acc_z;
      CHECK(std::abs(e.z_fk - rhs) <= 1e-9 * 1025.0 * 9.81 * 10.0);
    }
  }
  // Deep box-like section, head seas: Z_FK' = rho g B e^{-k D_eff}; for the semicircle (a1 = a3 = 0)
  // the long-wave limit is rho g B (1 - k A/B + ...).
  const auto semi = ch03::lewis_form(2.0, 1.0, pi / 2);
  const auto e = ch06::section_excitation(semi, 1e-4, std::sqrt(9.81e-4), pi, INFINITY, 1000.0, 9.81, {});
  CHECK(e.z_fk.real() / (1000.0 * 9.81 * 2.0) == doctest::Approx(1.0 - 1e-4 * (pi / 2) / 2.0).epsilon(1e-8));
}

TEST_CASE("ch06: finite depth tends to deep water for kh > pi") {
  // With kh = 2 pi the dispersion relation and depth functions differ from deep water by
  // e^{-2kh} ~ 3.5e-6, so loads agree to 1e-4 of rho g A_w; at kh = pi (e^{-2 pi} = 1.9e-3, tanh pi =
  // 0.9963) they agree to 1 %.
  const std::string base = "KG 0.17\nHEADINGS 180 120\nOMEGA 4.5\n";
  const auto deep = run(test::wigley_deck(3, 0.3, 0.1875, base));
  const double k = 4.5 * 4.5 / 9.81;
  const double zs = deep.c.ship.rho * deep.c.ship.g * deep.c.ship.hydrostatics.waterplane_area;
  for (const auto& pair_ : {std::pair{2.0 * pi, 1e-4}, std::pair{pi, 1e-2}}) {
    const double kh = pair_.first, tol = pair_.second;
    const auto fin = run(test::wigley_deck(3, 0.3, 0.1875, base + fmt::format("WATER_DEPTH {}\n", kh / k)));
    for (std::size_t h = 0; h < 2; ++h)
      for (Dof d : {Dof::surge, Dof::heave, Dof::pitch, Dof::sway, Dof::roll}) {
        const double sc = is_rotation(d) ? zs * 3.0 : zs;
        CHECK(std::abs(fin.wl.at(0, h, 0)(idx(d)) - deep.wl.at(0, h, 0)(idx(d))) <= tol * sc);
      }
  }
}

TEST_CASE("ch06: the two orbital-velocity definitions agree in long waves") {
  ch06::Options alt;
  alt.orbital = ch06::OrbitalVelocity::equivalent_elevation;
  const std::string deck = test::wigley_deck(3, 0.3, 0.1875, "KG 0.17\nLAMBDA_L 20\n");
  const auto a = run(deck), b = run(deck, alt);
  // Both definitions differ by O((kT)^2) = 4e-4 in the diffraction part, itself O(kT) of the total.
  CHECK(std::abs(a.wl.at(0, 0, 0)(idx(Dof::heave)) - b.wl.at(0, 0, 0)(idx(Dof::heave))) <=
        1e-3 * std::abs(a.wl.at(0, 0, 0)(idx(Dof::heave))));
}
