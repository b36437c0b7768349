// The sign check of the 2-D diagonal radiation damping (R815 ch.3.2): physically impossible
// coefficients are a named numerical failure, never printed. Guards issue 22 ("negative diagonal
// damping at zero speed"). No deck is known that makes either 2-D solver return a negative diagonal
// damping (both take it from the far-field wave, rho g^2 (eta/s)^2/omega^3, and the offsets that once
// did, half-breadth 1e6 m against BREADTH 2, are a deck error now), so the check is fed here directly.
#include <doctest/doctest.h>

#include <string>

#include "ch03_potential_2d/damping_check.hpp"
#include "ch03_potential_2d/lewis.hpp"
#include "ch03_potential_2d/multipole.hpp"
#include "core/error.hpp"

using namespace seastrip;

namespace {
// A box-like Lewis section, B = 10 m, T = 4 m, sigma = 0.95, solved at omega.
ch03::SectionHydrodynamics solved(double omega) {
  return ch03::solve_section(ch03::lewis_form(10.0, 4.0, 0.95 * 10.0 * 4.0), omega, 1025.0, 9.81);
}
std::string failure(const ch03::SectionHydrodynamics& h, int section, double omega) {
  try {
    ch03::check_radiation_damping(h, section, omega);
  } catch (const CalcError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("ch03: solved sections pass the radiation damping sign check at every frequency") {
  for (double omega : {0.05, 0.3, 0.8, 1.5, 3.0, 8.0}) CHECK(failure(solved(omega), 3, omega).empty());
}

TEST_CASE("ch03: a negative diagonal radiation damping is a numerical failure naming ch.3, section and omega") {
  const double omega = 0.8;
  const ch03::SectionHydrodynamics good = solved(omega);
  REQUIRE(good.heave.damping > 0.0);
  const double scale = omega * good.heave.added_mass + good.heave.damping;
  ch03::SectionHydrodynamics bad = good;
  bad.heave.damping = -1e-3 * scale;  // beyond round-off: 1000 times the tolerance
  const std::string msg = failure(bad, 7, omega);
  CHECK(msg.find("ch.3 (2-D potential coefficients), section 7, omega = 0.8000 rad/s: the diagonal radiation "
                 "damping N33' (heave) = -") == 0);
  CHECK(msg.find("is negative beyond round-off (tolerance 1e-06 of omega |M| + |N|") != std::string::npos);
  // the exit code of a numerical failure (5), not an internal error
  try {
    ch03::check_radiation_damping(bad, 7, omega);
    FAIL("no failure");
  } catch (const CalcError& e) {
    CHECK(e.exit_code() == ExitCode::calculation);
  }
  // sway and roll too
  bad = good;
  bad.sway.damping = -1e-3 * (omega * good.sway.added_mass + good.sway.damping);
  CHECK(failure(bad, 1, omega).find("N22' (sway)") != std::string::npos);
  bad = good;
  bad.roll.damping = -1e-3 * (omega * good.roll.added_mass + good.roll.damping);
  CHECK(failure(bad, 1, omega).find("N44' (roll)") != std::string::npos);
  // a negative value at round-off level (a damping that is really zero) is not a failure
  bad = good;
  bad.heave.damping = -1e-3 * ch03::negative_damping_tolerance * scale;
  CHECK(failure(bad, 7, omega).empty());
}
