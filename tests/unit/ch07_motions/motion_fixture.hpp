// Shared by the ch07 tests: a hull from deck text (hull_fixture.hpp) run through ch.5, ch.6 and
// ch.7 with the given chapter options.
#pragma once

#include <string>

#include "../ch05_hydromechanics/hull_fixture.hpp"
#include "ch05_hydromechanics/ch05_hydromechanics.hpp"
#include "ch06_wave_loads/ch06_wave_loads.hpp"
#include "ch07_motions/ch07_motions.hpp"

namespace seastrip::test {

struct MotionRun {
  Case c;
  ch05::ShipCoefficients co;
  ch06::WaveLoads wl;
  ch07::Rao rao;
};

inline MotionRun run_motions(const std::string& deck, const ch05::Options& o5 = {}, const ch06::Options& o6 = {}) {
  MotionRun r{make_case(deck), {}, {}, {}};
  Diagnostics diag;
  r.co = ch05::ship_coefficients(r.c.ship, r.c.lewis, test::table_for(r.c), r.c.conditions, o5, diag);
  r.wl = ch06::wave_loads(r.c.ship, r.c.lewis, r.c.conditions, r.co, o6);
  r.rao = ch07::motions(r.c.ship, r.co, r.wl);
  return r;
}

}  // namespace seastrip::test
