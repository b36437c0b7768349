// ch05: strip integration of the hydromechanic coefficients with speed [R815 ch.5].
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "ch03_potential_2d/surge.hpp"
#include "ch05_hydromechanics/ch05_hydromechanics.hpp"
#include "core/dof.hpp"
#include "hull_fixture.hpp"

using namespace seastrip;

namespace {
const int i1 = idx(Dof::surge), i2 = idx(Dof::sway), i3 = idx(Dof::heave), i4 = idx(Dof::roll), i5 = idx(Dof::pitch),
          i6 = idx(Dof::yaw);

/// Natural scale of a_kj: rho nabla times L^(number of rotational indices) (Capytaine-style).
double scale(const ch02::Ship& s, int k, int j) {
  const double m = s.rho * s.hydrostatics.volume;
  return m * std::pow(s.lpp, (k >= 3 ? 1 : 0) + (j >= 3 ? 1 : 0));
}

test::Case wigley_case(const char* speeds) {
  return test::make_case(
      test::wigley_deck(3.0, 0.3, 0.1875,
                        fmt::format("KG 0.17\nGYRADII 0.105 0.75 0.75\nSPEEDS FROUDE {}\nHEADINGS 180 90\n"
                                    "LAMBDA_L 0.5 1 2\n",
                                    speeds)));
}
}  // namespace

TEST_CASE("ch05: zero-speed added mass and damping matrices are symmetric") {
  for (const auto& c :
       {wigley_case("0"), test::make_case(test::box_deck(100, 20, 5, 21, "KG 5\nOMEGA 0.4 0.8 1.2\n"))}) {
    Diagnostics diag;
    const auto co = ch05::ship_coefficients(c.ship, c.lewis, test::table_for(c), c.conditions, {}, diag);
    for (const auto& e : co.values[0])
      for (int k = 0; k < 6; ++k)
        for (int j = 0; j < 6; ++j) {
          // 1e-8 of the natural scale: the only asymmetry source is M24' vs M42' of ch03, which come
          // from the same multipole solution and agree to round-off (ch03 check 4).
          const double s = scale(c.ship, k, j);
          CHECK(std::abs(e.A(k, j) - e.A(j, k)) <= 1e-8 * s);
          CHECK(std::abs(e.B(k, j) - e.B(j, k)) <= 1e-8 * s * e.omega_e);
        }
  }
}

TEST_CASE("ch05: speed relations b35 - b53 = 2V a33 and b26 - b62 = -2V a22 (end values zero)") {
  const auto c = wigley_case("0 0.3");
  Diagnostics diag;
  const auto co = ch05::ship_coefficients(c.ship, c.lewis, test::table_for(c), c.conditions, {}, diag);
  const double V = co.axes->speeds_ms[1];
  REQUIRE(V > 0.0);
  for (std::size_t j = 0; j < co.values[1].size(); ++j) {
    const auto& e = co.values[1][j];
    const double sa = scale(c.ship, 2, 2) * e.omega_e;  // damping scale rho nabla omega_e
    CHECK(std::abs((e.B(i3, i5) - e.B(i5, i3)) - 2.0 * V * e.A(i3, i3)) <= 1e-10 * sa * c.ship.lpp);
    CHECK(std::abs((e.B(i2, i6) - e.B(i6, i2)) + 2.0 * V * e.A(i2, i2)) <= 1e-10 * sa * c.ship.lpp);
    // Wigley ends are points (M' = 0), so the simplified forms of the table of
    // manual/theory/ch05_hydromechanic_loads.md §5.2 hold in the
    // continuous theory: b33 = int N33' (no speed term), b35 = -int N33' x + V a33, c55 speed part =
    // -V int N33' x - V^2 a33. Since session 3 int x^p M'_x uses the station derivative that ch.6 uses
    // (issue 16 item 4), not integration by parts, so they hold to its discretisation error: measured
    // 0.3 % of rho nabla omega_e L (21 stations); 1 %.
    const auto e0 = ch05::strip_coefficients(c.ship, e.sections, 0.0, {});
    CHECK(std::abs(e.B(i3, i3) - e0.B(i3, i3)) <= 1e-2 * sa);
    CHECK(std::abs(e.B(i3, i5) - (e0.B(i3, i5) + V * e.A(i3, i3))) <= 1e-2 * sa * c.ship.lpp);
    CHECK(std::abs((e.C(i5, i5) - e0.C(i5, i5)) - (V * e0.B(i3, i5) - V * V * e.A(i3, i3))) <=
          1e-2 * V * sa * c.ship.lpp);
    CHECK(std::abs(e.C(i2, i6) + V * e0.B(i2, i2)) <= 1e-10 * sa * V);
  }
}

TEST_CASE("ch05: exact hydrostatic restoring and rigid-body terms") {
  const auto c = test::make_case(test::box_deck(100, 20, 5, 21, "KG 5\nOMEGA 0.5\n"));
  Diagnostics diag;
  const auto co = ch05::ship_coefficients(c.ship, c.lewis, test::table_for(c), c.conditions, {}, diag);
  const auto& C = co.values[0][0].C;
  const double rg = c.ship.rho * c.ship.g;
  // Box 100 x 20 x 5 with G at midship: A_w = 2000 m^2, GM_T = KB + B^2/(12 T) - KG = 2.5 + 6.667 - 5.
  CHECK(C(i3, i3) == doctest::Approx(rg * 2000.0).epsilon(1e-10));
  CHECK(C(i4, i4) == doctest::Approx(rg * 10000.0 * (2.5 + 400.0 / 60.0 - 5.0)).epsilon(1e-9));
  CHECK(std::abs(C(i3, i5)) <= 1e-9 * rg * 2000.0 * 100.0);
  // c55 = rho g (I_L + nabla (KB - KG)), I_L = B L^3/12.
  CHECK(C(i5, i5) == doctest::Approx(rg * (20.0 * 1e6 / 12.0 + 10000.0 * (2.5 - 5.0))).epsilon(1e-9));
}

TEST_CASE("ch05: heave natural frequency of a box barge is close to the Lewis-box estimate") {
  // Theory ch05 check 5: sqrt(c33/(m + a33)) with a33 from ch03 at that frequency; a self-consistent
  // fixed point, checked against 2-D strip values (no 3-D end correction in strip theory).
  const auto c = test::make_case(test::box_deck(100, 20, 5, 21, "KG 5\nOMEGA 0.9\n"));
  Diagnostics diag;
  const auto co = ch05::ship_coefficients(c.ship, c.lewis, test::table_for(c), c.conditions, {}, diag);
  const auto& e = co.values[0][0];
  const double w0 = std::sqrt(e.C(i3, i3) / (co.mass(i3, i3) + e.A(i3, i3)));
  // Rough hand value: a33 ~ 0.8 rho B^2 L pi/8 for a box with B/T = 4 near xi_b ~ 0.8, giving w0 ~ 0.9 rad/s.
  CHECK(w0 == doctest::Approx(0.9).epsilon(0.15));
}

TEST_CASE("ch05: end terms only matter at a transom and only with speed") {
  const auto c = test::make_case(test::box_deck(100, 20, 5, 21, "KG 5\nSPEEDS MS 0 5\nOMEGA 0.6\n"));
  Diagnostics diag;
  ch05::Options drop;
  drop.end_terms = false;
  const auto keep_c = ch05::ship_coefficients(c.ship, c.lewis, test::table_for(c), c.conditions, {}, diag);
  const auto drop_c = ch05::ship_coefficients(c.ship, c.lewis, test::table_for(c), c.conditions, drop, diag);
  const double s = scale(c.ship, 2, 2) * 0.6;
  CHECK((keep_c.values[0][0].B - drop_c.values[0][0].B).cwiseAbs().maxCoeff() <= 1e-12 * s * 1e4);
  // At V = 5 m/s the box has M33' != 0 at both ends: b33 = int N33' - V [M33']_A^F, but [M33'] = 0 for
  // equal end sections; b35 differs by V [x M33']_A^F = V L M33'(end) != 0.
  const auto& k1 = keep_c.values[1][0];
  const auto& d1 = drop_c.values[1][0];
  const double m_end = k1.sections.front().m33;
  CHECK(k1.B(i3, i5) - d1.B(i3, i5) == doctest::Approx(5.0 * 100.0 * m_end).epsilon(1e-9));
}

TEST_CASE("ch05: surge (Sargent-Kaplan added mass) integrates to alpha rho nabla") {
  // Lamb's factor at L/B = 5 is 0.059 (manual/theory/ch03_potential_coefficients.md, check 11).
  CHECK(ch03::surge_added_mass_factor(5.0, 1.0) == doctest::Approx(0.0591).epsilon(0.01));
  const auto c = wigley_case("0");
  Diagnostics diag;
  const auto co = ch05::ship_coefficients(c.ship, c.lewis, test::table_for(c), c.conditions, {}, diag);
  const double alpha = ch03::surge_added_mass_factor(c.ship.lpp, c.ship.breadth);
  // Integral of the trapezoid-normalised distribution by Simpson: agrees to the difference of the two rules.
  CHECK(co.values[0][0].A(i1, i1) == doctest::Approx(alpha * c.ship.rho * c.ship.hydrostatics.volume).epsilon(0.03));
  CHECK(co.values[0][0].B(i1, i1) >= 0.0);
  (void)i4;
}

TEST_CASE("ch05: surge of a full-ended box barge is not zero (guards issue 16 item 2)") {
  // A 100 x 20 x 5 m box: A_s is constant, so the old distribution by |dA_s/dx| had nothing to
  // distribute by and gave A11 = B11 = A15 = 0 silently. The area curve jumps at both ends, and
  // those jumps carry the whole distribution. Expected total: Sargent & Kaplan's alpha rho nabla
  // with alpha(L/B = 5) = 0.059 [R815 ch.3.1]. Literature band 5-10 % of the mass: the spheroid
  // value is the lower end; a blunt box has more (tabulated 3-D added mass of rectangular prisms
  // moving along their axis, e.g. DNV-RP-C205 table A-2, is about 0.1 of the displaced volume at
  // length/side 7, the double body of this box); the test asks for alpha rho nabla to round-off
  // (1e-12: ch.5 integrates the lumped end values with the very weights they were divided by)
  // and for the 5-10 % band.
  for (const bool lewis_profile : {false, true}) {
    CAPTURE(lewis_profile);
    const auto c = test::make_case(test::box_deck(100, 20, 5, 21, "KG 5\nOMEGA 0.4 0.8 1.2\n"));
    Diagnostics diag;
    ch03::TableOptions o;
    o.surge = lewis_profile ? ch05::SurgeMethod::longitudinal_lewis : ch05::SurgeMethod::sargent_kaplan;
    const auto co = ch05::ship_coefficients(c.ship, c.lewis, test::table_for(c, o), c.conditions, {}, diag);
    const double mass = c.ship.rho * c.ship.hydrostatics.volume;
    for (const auto& e : co.values[0]) {
      CAPTURE(e.omega_e);
      const double a11 = e.A(i1, i1), b11 = e.B(i1, i1);
      MESSAGE(fmt::format("omega {:.2f}: A11/m = {:.4f}, B11/(m omega) = {:.4f}", e.omega_e, a11 / mass,
                          b11 / (mass * e.omega_e)));
      CHECK(b11 > 0.0);
      if (!lewis_profile) {
        const double alpha = ch03::surge_added_mass_factor(100, 20);
        CHECK(a11 == doctest::Approx(alpha * mass).epsilon(1e-12));
        CHECK(a11 / mass > 0.05);
        CHECK(a11 / mass < 0.10);
        // Kaplan-Jacobs has dB/dx = 0 here: all of B11 is the two end faces as piston wavemakers,
        // 2 x 2 rho omega B I^2 (Havelock 1929; deep water, k = omega^2/g) with the Haskind profile of
        // ch.3 (sigma clamped to 0.98, N = 49): I = int_{-T}^0 (1 - (|z|/T)^N) e^{kz} dz, here by
        // composite Simpson on 2000 intervals (error ~1e-12 of I). The 16-point Gauss rule of ch.3
        // misses the t^49 boundary layer by < 1e-4 of I, so 1e-3 on B11.
        const double k = e.omega_e * e.omega_e / c.ship.g, T = 5.0;
        const int nS = 2000;
        double I = 0.0;
        for (int j = 0; j <= nS; ++j) {
          const double t = static_cast<double>(j) / nS, wS = (j == 0 || j == nS) ? 1.0 : (j % 2 ? 4.0 : 2.0);
          I += wS * (1.0 - std::pow(t, 49.0)) * std::exp(-k * T * t);
        }
        I *= T / (3.0 * nS);
        CHECK(b11 == doctest::Approx(4.0 * c.ship.rho * e.omega_e * 20.0 * I * I).epsilon(1e-3));
      } else {
        CHECK(a11 > 0.0);
      }
      // Surge-pitch coupling through the lever z_b' - z_G = -T/2 - (KG - T) = -2.5 m.
      CHECK(e.A(i1, i5) == doctest::Approx(-2.5 * a11).epsilon(1e-9));
    }
  }
}

TEST_CASE("ch05: surge distribution of a hull with zero end areas is unchanged (issue 16 item 2)") {
  // The Wigley hull closes at both ends: the end jumps are zero and the weights are the
  // |dA_s/dx| / int |dA_s/dx| dx (trapezoid) of before, recomputed here independently.
  const auto c = wigley_case("0");
  std::vector<double> x, a;
  for (const auto& s : c.ship.sections) {
    x.push_back(s.x);
    a.push_back(s.area);
  }
  REQUIRE(a.front() == 0.0);
  REQUIRE(a.back() == 0.0);
  const auto slope = ch03::station_derivative(x, a);
  double norm = 0.0;
  for (std::size_t i = 1; i < x.size(); ++i)
    norm += 0.5 * (std::abs(slope[i]) + std::abs(slope[i - 1])) * (x[i] - x[i - 1]);
  const auto w = ch03::surge_distribution(x, a);
  for (std::size_t i = 0; i < x.size(); ++i) CHECK(w[i] == doctest::Approx(std::abs(slope[i]) / norm).epsilon(1e-14));
}
