// ch07: equations of motion and transfer functions [R815 ch.7].
#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "motion_fixture.hpp"
#include "ch07_motions/ch07_motions.hpp"
#include "core/constants.hpp"
#include "core/dof.hpp"
#include "core/error.hpp"

using namespace seastrip;

namespace {
using Run = test::MotionRun;
Run run(const std::string& deck) { return test::run_motions(deck); }
std::complex<double> m(const ch07::Rao& r, std::size_t s, std::size_t h, std::size_t w, Dof d) {
  return r.at(s, h, w)(idx(d));
}
// A stable box barge, all modes free: GM_T = 2.5 + 6.67 - 4 = 5.17 m.
const std::string barge = test::box_deck(100, 20, 5, 21, "KG 4\nGYRADII 7 25 25\n");
}  // namespace

TEST_CASE("ch07: long head waves: heave -> 1 and pitch -> wave slope, with and without speed") {
  // lambda = 40 L: heave and pitch follow the wave to O(kL)^2 and O(omega/omega_0)^2, ~1e-3 here;
  // the diffraction term ~ k a33/(rho A_w) adds ~1 % to the force but cancels in the response. 2 %.
  const auto r = run(barge + "SPEEDS FROUDE 0 0.2\nHEADINGS 180\nLAMBDA_L 40\n");
  for (std::size_t s = 0; s < 2; ++s) {
    const double k = r.rao.axes->wave_numbers[0];
    CHECK(std::abs(m(r.rao, s, 0, 0, Dof::heave)) == doctest::Approx(1.0).epsilon(0.02));
    CHECK(std::abs(m(r.rao, s, 0, 0, Dof::pitch)) / k == doctest::Approx(1.0).epsilon(0.02));
    // phases: heave in phase with the wave at G; pitch = k sin(omega_e t) (bow down on the up-slope): -90 deg
    CHECK(std::abs(std::arg(m(r.rao, s, 0, 0, Dof::heave))) < 0.03);
    CHECK(std::arg(m(r.rao, s, 0, 0, Dof::pitch)) == doctest::Approx(-pi / 2).epsilon(0.02));
  }
}

TEST_CASE("ch07: long beam waves at zero speed: heave -> 1, roll -> wave slope, sway -> 1 at -90 deg") {
  // lambda = 40 L = 4000 m, omega = 0.12 rad/s, far below roll resonance (0.9 rad/s): 2 %.
  const auto r = run(barge + "HEADINGS 90\nLAMBDA_L 40\n");
  const double k = r.rao.axes->wave_numbers[0];
  CHECK(std::abs(m(r.rao, 0, 0, 0, Dof::heave)) == doctest::Approx(1.0).epsilon(0.02));
  CHECK(std::abs(m(r.rao, 0, 0, 0, Dof::roll)) / k == doctest::Approx(1.0).epsilon(0.02));
  // sway follows the orbital displacement zeta sin(chi) at G: complex amplitude -i.
  const auto y = m(r.rao, 0, 0, 0, Dof::sway);
  CHECK(std::abs(y) == doctest::Approx(1.0).epsilon(0.02));
  CHECK(std::arg(y) == doctest::Approx(-pi / 2).epsilon(0.02));
  // roll: the ship follows the wave slope; for waves travelling to port (mu = 90) the surface slope
  // d zeta/dy = k sin(omega t) at G, and phi > 0 lifts port: phi = k sin(omega t) -> -i k (-90 deg).
  CHECK(std::arg(m(r.rao, 0, 0, 0, Dof::roll)) == doctest::Approx(-pi / 2).epsilon(0.02));
}

TEST_CASE("ch07: head and following seas give no lateral motions of a symmetric ship") {
  const auto r = run(barge + "SPEEDS FROUDE 0 0.25\nHEADINGS 180 0\nLAMBDA_L 0.5 1 2 4\n");
  for (std::size_t s = 0; s < 2; ++s)
    for (std::size_t h = 0; h < 2; ++h)
      for (std::size_t w = 0; w < 4; ++w)
        for (Dof d : {Dof::sway, Dof::roll, Dof::yaw})
          CHECK(std::abs(m(r.rao, s, h, w, d)) <= 1e-10);  // m/m or rad/m; O(1) motions are the scale
}

TEST_CASE("ch07: fore-aft symmetric hull at zero speed: |X(mu)| = |X(180 - mu)| for heave and roll") {
  const auto r = run(test::wigley_deck(3, 0.6, 0.1875,
                                       "KG 0.1\nGYRADII 0.21 0.75 0.75\nHEADINGS 30 150 60 120\n"
                                       "LAMBDA_L 0.5 0.8 1 1.5 3\n"));
  for (std::size_t w = 0; w < 5; ++w)
    for (std::size_t h = 0; h < 4; h += 2)
      for (Dof d : {Dof::heave, Dof::roll, Dof::sway}) {
        const double a = std::abs(m(r.rao, 0, h, w, d)), b = std::abs(m(r.rao, 0, h + 1, w, d));
        CHECK(a == doctest::Approx(b).epsilon(1e-8).scale(1e-12));  // mirror-exact up to round-off
      }
}

TEST_CASE("ch07: every solved motion satisfies its equations of motion") {
  // An independent check of the solve (the solver's own residual test throws, so checking its
  // stored residual could not fail): rebuild K s = F, K = -omega_e^2 (m + a) + i omega_e b + c
  // [R815 ch.2.5, ch.7], from ch.5's coefficients and ch.6's loads of every case, with omega_e
  // floored as ch.7 solves it. Rows and columns are equilibrated by D = diag(|K_ii|^-1/2) (forces
  // and moments, lengths and angles differ by L^2), and the normwise backward error
  // |D (K s - F)|_inf / (|D K D|_inf |D^-1 s|_inf + |D F|_inf) must stay below 1e-12: a stable 6x6 LU
  // leaves ~1e-16 whatever the conditioning (sway and yaw at speed in long waves are nearly
  // singular), while a wrong sign, a missing term or a dropped coupling leaves O(1e-3..1).
  const auto r = run(barge + "SPEEDS KNOTS 0 10 20\nHEADINGS 0 30 60 90 120 150 180\nOMEGA_RANGE 0.2 1.6 0.1\n");
  double worst = 0.0;
  for (std::size_t s = 0; s < r.rao.axes->n_speeds(); ++s)
    for (std::size_t h = 0; h < r.rao.axes->n_headings(); ++h)
      for (std::size_t w = 0; w < r.rao.axes->n_frequencies(); ++w) {
        const std::size_t f = r.rao.axes->flat(s, h, w);
        const double we = r.rao.axes->omega_e[f], fl = r.co.omega_e_floor;
        const double om = std::abs(we) < fl ? (we < 0.0 ? -fl : fl) : we;
        const auto& c = r.co.at(s, h, w);
        const ch07::Vector6cd& x = r.rao.motion[f];
        const ch06::Vector6cd& F = r.wl.force[f];
        REQUIRE(x.allFinite());
        Eigen::Matrix<std::complex<double>, 6, 6> K;
        for (int i = 0; i < 6; ++i)
          for (int j = 0; j < 6; ++j) K(i, j) = {-om * om * (r.co.mass(i, j) + c.A(i, j)) + c.C(i, j), om * c.B(i, j)};
        Eigen::Matrix<double, 6, 1> d;
        for (int i = 0; i < 6; ++i) d(i) = std::abs(K(i, i)) > 0.0 ? 1.0 / std::sqrt(std::abs(K(i, i))) : 1.0;
        const Eigen::Matrix<std::complex<double>, 6, 6> Ks = d.asDiagonal() * K * d.asDiagonal();
        const ch07::Vector6cd y = d.cwiseInverse().asDiagonal() * x, Fs = d.asDiagonal() * F;
        const double res = (Ks * y - Fs).cwiseAbs().maxCoeff();
        const double scale = Ks.cwiseAbs().rowwise().sum().maxCoeff() * y.cwiseAbs().maxCoeff() +
                             Fs.cwiseAbs().maxCoeff();
        if (scale > 0.0) worst = std::max(worst, res / scale);
      }
  MESSAGE("largest normwise backward error: " << worst);
  CHECK(worst < 1e-12);
}

TEST_CASE("ch07: following seas with omega_e through zero are solved at the floor, finite") {
  // Fn 0.3 following seas: omega_e = 0 at omega = g/V = 1.81 rad/s for L = 100 m.
  const auto r = run(barge + "SPEEDS FROUDE 0.3\nHEADINGS 0 45\nOMEGA_RANGE 0.3 3.0 0.05\n");
  bool negative = false;
  for (double we : r.rao.axes->omega_e) negative = negative || we < 0.0;
  CHECK(negative);
  for (const auto& v : r.rao.motion) CHECK(v.allFinite());
}

TEST_CASE("ch07: a singular system throws CalcError naming the chapter") {
  ch05::EncounterCoefficients zero;
  CalcContext where;
  where.chapter = "ch.7 (equations of motion)";
  where.omega = 1.0;
  ch07::Vector6cd f = ch07::Vector6cd::Ones();
  CHECK_THROWS_AS(ch07::solve_motion(ch05::Matrix6d::Zero(), zero, 1.0, f, {true, true, true, true, true, true}, where),
                  CalcError);
  // restrained modes are removed: only heave free with c33 > 0 at omega_e = 0 is regular
  zero.C(2, 2) = 1.0;
  const auto s = ch07::solve_motion(ch05::Matrix6d::Zero(), zero, 0.0, f, {false, false, true, false, false, false},
                                    where);
  CHECK(s(2).real() == doctest::Approx(1.0));
  CHECK(std::abs(s(0)) == 0.0);
}

TEST_CASE("ch07: points of interest: kinematics, gravity component and relative motion") {
  ch07::Rao rao;
  Axes axes;
  axes.speeds_ms = {0.0};
  axes.froude = {0.0};
  axes.headings_rad = {pi};
  axes.omegas = {1.0};
  axes.wave_numbers = {1.0 / 9.81};
  axes.omega_e = {1.0};
  rao.axes = Axes::share(axes);
  rao.motion = {ch07::Vector6cd::Zero()};
  rao.residual = {0.0};
  ch02::Ship ship;
  ship.loading.xg = 50.0;
  ship.loading.kg = 5.0;
  ship.g = 9.81;
  // (5) zero motion: the relative motion is the incident wave, unit modulus.
  auto p = ch07::point_motions(ship, rao, {{"bow", 95.0, 0.0, 12.0}});
  CHECK(std::abs(p.response[0][0].relative_motion) == doctest::Approx(1.0));
  // (4) static heel phi > 0 (port up): felt a_y = +g phi; static bow-down trim theta: a_x = -g theta.
  axes.omega_e = {0.0};
  rao.axes = Axes::share(axes);
  rao.motion[0](idx(Dof::roll)) = 0.01;
  rao.motion[0](idx(Dof::pitch)) = 0.02;
  p = ch07::point_motions(ship, rao, {{"g", 50.0, 0.0, 5.0}});
  CHECK(p.response[0][0].felt_acceleration(1).real() == doctest::Approx(9.81 * 0.01));
  CHECK(p.response[0][0].felt_acceleration(0).real() == doctest::Approx(-9.81 * 0.02));
  // a keel point (0, 0, -d) under pure roll phi moves +d phi to port (ch02 check 4).
  const auto d = ch07::local_displacement(rao.motion[0], 0.0, 0.0, -5.0);
  CHECK(d(1).real() == doctest::Approx(5.0 * 0.01));
}

TEST_CASE("ch07: Wigley III at zero speed vs the measurements of Journee (1992), lambda/L >= 1") {
  // The deck of decks/wigley3 (heave and pitch free), head seas, Fn = 0. Measured data:
  // tests/data/wigley_III_zero_speed_heave_pitch_journee1992.csv (z_a/zeta_a, theta_a L/(2 pi zeta_a)).
  // Agreement achieved for lambda/L = 1 ... 2 (see manual/ch07_transfer_functions.md):
  //   heave within 0.05 (computed 3-9 % high at lambda/L 1.25-2),
  //   pitch within 0.09 in theta_a L/(2 pi zeta_a) (computed 9-14 % low, phases within 8 deg).
  // Tolerances: 0.06 heave, 0.10 pitch, 12 deg phase (measurement scatter of this data set is of the
  // same order: see the short-wave outliers flagged in the data header).
  std::ifstream deck_file(std::string(SEASTRIP_SOURCE_DIR) + "/decks/wigley3/wigley3.dat");
  std::stringstream deck_text;
  deck_text << deck_file.rdbuf();
  std::string text = deck_text.str();
  // same ship, measured wave lengths only, zero speed
  text = text.substr(0, text.find("SPEEDS")) + "SPEEDS FROUDE 0\nHEADINGS 180\nLAMBDA_L 1.0 1.25 1.5 1.75 2.0\n" +
         text.substr(text.find("STATION"));
  const auto r = run(text);
  const double L = r.c.ship.lpp;
  std::ifstream data(std::string(SEASTRIP_TEST_DATA) + "/wigley_III_zero_speed_heave_pitch_journee1992.csv");
  std::string line;
  int n = 0;
  while (std::getline(data, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("model", 0) == 0) continue;
    double lam = 0, heave = 0, pitch = 0, ez = 0, et = 0;
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream in(line.substr(line.find(' ')));
    in >> lam >> heave >> pitch >> ez >> et;
    if (lam < 1.0) continue;
    // find the computed wave length
    for (std::size_t w = 0; w < r.rao.axes->n_frequencies(); ++w) {
      const double lam_c = 2.0 * pi / r.rao.axes->wave_numbers[w] / L;
      if (std::abs(lam_c - lam) > 1e-6) continue;
      const double z = std::abs(m(r.rao, 0, 0, w, Dof::heave));
      const double t = std::abs(m(r.rao, 0, 0, w, Dof::pitch)) * L / (2.0 * pi);
      MESSAGE("lambda/L " << lam << ": heave " << z << " (measured " << heave << "), pitch " << t << " (measured "
                          << pitch << ")");
      CHECK(std::abs(z - heave) <= 0.06);
      CHECK(std::abs(t - pitch) <= 0.10);
      auto wrap = [](double a) { return std::remainder(a, 360.0); };
      CHECK(std::abs(wrap(rad_to_deg(std::arg(m(r.rao, 0, 0, w, Dof::heave))) - ez)) <= 12.0);
      CHECK(std::abs(wrap(rad_to_deg(std::arg(m(r.rao, 0, 0, w, Dof::pitch))) - et)) <= 12.0);
      ++n;
    }
  }
  CHECK(n == 5);
}
