// ch07: long-wave limits of the motions at forward speed on tapered hulls [R815 ch.5-7].
// Guards issue 16 item 4: the speed terms V M'_x of the radiation (ch.5) and of the diffraction
// (ch.6) must use one discrete d/dx so that they cancel in long waves (Korvin-Kroukovsky & Jacobs
// 1957: the relative motion of the water and the section vanishes, and with it every term of the
// operator (D/Dt)[M' (.)] + N' (.)). A box (constant M') cannot see a mismatch; a Wigley and the
// Series 60 can.
#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "motion_fixture.hpp"
#include "ch07_motions/ch07_motions.hpp"
#include "core/constants.hpp"
#include "core/dof.hpp"

using namespace seastrip;

namespace {
using Run = test::MotionRun;
Run run(const std::string& deck) {
  ch05::Options o5;
  ch06::Options o6;
  o5.end_terms = o6.end_terms = deck.find("END_TERMS OFF") == std::string::npos;
  return test::run_motions(deck, o5, o6);
}
double amp(const Run& r, std::size_t s, std::size_t h, std::size_t w, Dof d) {
  return std::abs(r.rao.at(s, h, w)(idx(d)));
}
std::string file_text(const std::string& rel) {
  std::ifstream f(std::string(SEASTRIP_SOURCE_DIR) + "/" + rel);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}
/// The hull (STATION cards and main dimensions) of decks/series60_cb080 with other conditions.
std::string series60(const std::string& conditions) {
  std::string t = file_text("decks/series60_cb080/series60_cb080.dat");
  std::string head = t.substr(0, t.find("SPEEDS"));
  return head + conditions + "\n" + t.substr(t.find("STATION"));
}
}  // namespace

TEST_CASE("ch07: long head and bow-quartering waves at speed: heave -> 1, pitch -> k |cos mu| (Wigley III, Series 60)") {
  // guards issue 16 item 4.
  struct Hull {
    const char* name;
    std::string deck;
  };
  // Wigley III (L/B = 10, B/T = 1.6, Journee 1992), 21 stations, Fn 0.3; heave and pitch free.
  const Hull hulls[] = {
      {"wigley", test::wigley_deck(3.0, 0.3, 0.1875,
                                   "KG 0.170\nGYRADII 0.105 0.75 0.75\nFREE_MODES HEAVE PITCH\nSPEEDS FROUDE 0 0.3\n"
                                   "HEADINGS 180 135\nLAMBDA_L 100 400\n")},
      {"series60", series60("FREE_MODES HEAVE PITCH\nSPEEDS FROUDE 0 0.25\nHEADINGS 180 135\nLAMBDA_L 100 400")},
  };
  for (const Hull& hull : hulls) {
    const auto r = run(hull.deck);
    for (std::size_t s = 0; s < 2; ++s)
      for (std::size_t h = 0; h < 2; ++h)
        for (std::size_t w = 0; w < 2; ++w) {
          const double k = r.rao.axes->wave_numbers[w];
          const double cmu = std::abs(std::cos(r.rao.axes->headings_rad[h]));
          const double z = amp(r, s, h, w, Dof::heave), t = amp(r, s, h, w, Dof::pitch) / (k * cmu);
          MESSAGE(hull.name << " Fn " << r.rao.axes->froude[s] << " mu " << rad_to_deg(r.rao.axes->headings_rad[h])
                            << " lambda/L " << 2 * pi / k / r.c.ship.lpp << ": heave " << z << ", pitch/(k|cos mu|) "
                            << t);
          // Measured after the fix: heave within 0.04 %, pitch 0.988-0.995 at speed (1.000 at V = 0),
          // the same at lambda/L = 100 and 400: a discretisation residual of the 21 stations (one-sided
          // slopes at the ends, the section-to-section variation of the area-mean orbital velocity),
          // not a long-wave term. 1.5 % at lambda/L = 100, 1 % at 400; before the fix the mismatch of
          // the discrete speed terms gave pitch 0.83-0.95 (Wigley) and 0.90-0.97 (Series 60), growing
          // with the wave length.
          const double tol = 2 * pi / k / r.c.ship.lpp < 200 ? 0.015 : 0.01;  // lambda/L 100 : 400
          CHECK(z == doctest::Approx(1.0).epsilon(tol));
          CHECK(t == doctest::Approx(1.0).epsilon(tol));
        }
  }
}

TEST_CASE(
    "ch07: long beam waves on the Series 60 at 0 and 10 kn: roll/(k zeta_a) (1 - (omega/omega0)^2) -> 1 and heave -> 1") {
  // guards issue 16 item 7 (and item 4 at 10 kn): the Froude-Krylov roll moment must come from the geometry of the
  // restoring c44 = rho g nabla GM_T (the offsets), not from the (clipped) Lewis contours, or the
  // static balance of long waves is broken (was 1.024 at GM 2.3 m, 1.09 at GM 0.3 m).
  // In long beam waves the ship follows the wave: sway with the orbital motion, roll with the
  // wave slope k zeta_a, less the inertia (I44 + a44) omega^2 against c44. The factor leaves out the
  // sway-roll coupling terms (a24, z_G a22) of the same order (omega/omega0)^2: measured 0.985-0.995
  // at lambda/L = 100 (GM 0.3 m: omega0 small), 0.996-0.999 at lambda/L = 400. 0.5 % at 400, 2 % at
  // 100. Before the fix: 1.025-1.029 (GM 1.16 m), 1.11-1.12 (GM 0.3 m), 1.12-4.5 at 10 kn.
  const std::string base = series60("SPEEDS KNOTS 0 10\nHEADINGS 90\nLAMBDA_L 100 400");
  for (const double gm : {0.0, 0.3}) {  // 0: the deck's KG (GM_T about 2.3 m)
    std::string deck = base;
    if (gm > 0.0) {
      const auto probe = test::make_case(base);
      const std::size_t at = deck.find("KG");
      deck = deck.substr(0, at) + fmt::format("KG {:.6f}", probe.ship.hydrostatics.km_t - gm) +
             deck.substr(deck.find('\n', at));
    }
    const auto r = run(deck);
    for (std::size_t s = 0; s < r.rao.axes->n_speeds(); ++s)
      for (std::size_t w = 0; w < 2; ++w) {
        const double k = r.rao.axes->wave_numbers[w];
        const double we = std::abs(r.rao.axes->encounter_frequency(s, 0, w));
        const auto& co = r.co.at(s, 0, w);
        const int i4 = idx(Dof::roll);
        const double omega0_sq = co.C(i4, i4) / (r.co.mass(i4, i4) + co.A(i4, i4));
        const double roll = amp(r, s, 0, w, Dof::roll) / k * (1.0 - we * we / omega0_sq);
        MESSAGE("Series 60 GM " << r.c.ship.hydrostatics.gm_t << " V " << r.rao.axes->speeds_ms[s] << " lambda/L "
                                << 2 * pi / k / r.c.ship.lpp << ": roll/(k zeta_a) (1 - (w/w0)^2) " << roll
                                << ", heave " << amp(r, s, 0, w, Dof::heave));
        CHECK(roll == doctest::Approx(1.0).epsilon(2 * pi / k / r.c.ship.lpp < 200 ? 0.02 : 0.005));  // 100 : 400
        CHECK(amp(r, s, 0, w, Dof::heave) == doctest::Approx(1.0).epsilon(0.005));
      }
  }
}

TEST_CASE("ch07: long bow-quartering waves on the Series 60, all modes free: sway, roll, yaw at speed") {
  // guards issue 16 items 4 and 7 for the lateral modes. Limits (continuous strip theory, the
  // sections follow the water): sway -> (omega/omega_e)^2 sin mu (the ship's acceleration -omega_e^2 y
  // must equal the water's -omega^2 times the orbital displacement), roll as in beam seas with
  // k sin mu, heave -> 1, pitch -> k |cos mu|. Measured: sway 0.998-1.010, roll 0.993-0.999, heave
  // within 0.02 %, pitch 0.995-1.000. Tolerances: 2 % (sway, roll 1 %) at lambda/L = 100, 0.5 % at 400.
  // Yaw is printed only: at V = 0 it is 3 % below k |sin mu cos mu| (omega/omega_e)^2 and at 10 kn far
  // below (0.65 at 400, 0.14 at 100); the speed terms c26, c66 (no restoring) make that simple
  // limit wrong at speed, and no sourced long-wave yaw limit is checked here (open, issue 16 item 4).
  const auto r = run(series60("SPEEDS KNOTS 0 10\nHEADINGS 135\nLAMBDA_L 100 400"));
  const double mu = r.rao.axes->headings_rad[0];
  for (std::size_t s = 0; s < r.rao.axes->n_speeds(); ++s)
    for (std::size_t w = 0; w < 2; ++w) {
      const double k = r.rao.axes->wave_numbers[w], omega = r.rao.axes->omegas[w];
      const double we = std::abs(r.rao.axes->encounter_frequency(s, 0, w));
      const auto& co = r.co.at(s, 0, w);
      const int i4 = idx(Dof::roll);
      const double omega0_sq = co.C(i4, i4) / (r.co.mass(i4, i4) + co.A(i4, i4));
      const double f = omega * omega / (we * we);
      const double sway = amp(r, s, 0, w, Dof::sway) / (std::sin(mu) * f);
      const double roll = amp(r, s, 0, w, Dof::roll) / (k * std::sin(mu)) * (1.0 - we * we / omega0_sq);
      const double yaw = amp(r, s, 0, w, Dof::yaw) / (k * std::abs(std::sin(mu) * std::cos(mu)) * f);
      MESSAGE("V " << r.rao.axes->speeds_ms[s] << " lambda/L " << 2 * pi / k / r.c.ship.lpp << ": sway " << sway
                   << " roll " << roll << " yaw " << yaw << " heave " << amp(r, s, 0, w, Dof::heave) << " pitch "
                   << amp(r, s, 0, w, Dof::pitch) / (k * std::abs(std::cos(mu))));
      const bool longest = 2 * pi / k / r.c.ship.lpp > 200;  // lambda/L 400 : 100
      CHECK(sway == doctest::Approx(1.0).epsilon(longest ? 0.005 : 0.02));
      CHECK(roll == doctest::Approx(1.0).epsilon(longest ? 0.005 : 0.01));
      CHECK(amp(r, s, 0, w, Dof::heave) == doctest::Approx(1.0).epsilon(longest ? 0.005 : 0.01));
      CHECK(amp(r, s, 0, w, Dof::pitch) / (k * std::abs(std::cos(mu))) ==
            doctest::Approx(1.0).epsilon(longest ? 0.005 : 0.01));
    }
}
