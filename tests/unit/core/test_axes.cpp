// Guards issue 19 item 5: one immutable axes object (core/axes.hpp) shared by every result of a
// run, instead of a copy of the speed, heading and frequency axes in each result type.
#include <doctest/doctest.h>

#include <cmath>

#include "core/axes.hpp"
#include "deck/parse.hpp"
#include "pipeline.hpp"

using namespace seastrip;

TEST_CASE("core: Axes::flat is speed-major, then heading, then frequency, and select keeps omega_e") {
  Axes a;
  a.speeds_ms = {0.0, 2.0};
  a.froude = {0.0, 0.2};
  a.headings_rad = {0.0, 1.0, 2.0};
  a.omegas = {0.5, 1.0, 1.5, 2.0};
  a.wave_numbers = {0.025, 0.1, 0.23, 0.4};
  for (std::size_t f = 0; f < 24; ++f) a.omega_e.push_back(static_cast<double>(f));
  a.check();
  CHECK(a.size() == 24);
  CHECK(a.flat(1, 2, 3) == 23);
  CHECK(a.flat(1, 0, 0) == 12);
  CHECK(a.encounter_frequency(0, 1, 2) == 6.0);
  const Axes b = a.select(1, {2, 0});
  b.check();
  CHECK(b.speeds_ms == std::vector<double>{2.0});
  CHECK(b.froude == std::vector<double>{0.2});
  CHECK(b.headings_rad == std::vector<double>{2.0, 0.0});
  CHECK(b.encounter_frequency(0, 0, 1) == a.encounter_frequency(1, 2, 1));
  CHECK(b.encounter_frequency(0, 1, 3) == a.encounter_frequency(1, 0, 3));
  CHECK(Axes::none() != nullptr);
  CHECK(Axes::none()->size() == 0);
}

TEST_CASE("pipeline: ch.5, ch.6, ch.7, ch.8 and ch.9 hold the run's one axes object, not copies") {
  Diagnostics diag;
  const auto d = deck::read_deck_from_text("box.dat",
                                           "TITLE box\nLPP 10\nBREADTH 2\nDRAUGHT 1\nKG 0.5\nGYRADII 0.7 2.5 2.5\n"
                                           "STATION 0 0 0 1 0 1 1\nSTATION 5 0 0 1 0 1 1\nSTATION 10 0 0 1 0 1 1\n"
                                           "SPEEDS FROUDE 0 0.2\nHEADINGS 180 135\nOMEGA_RANGE 1 3 0.5\nOUTPUT all\n",
                                           diag);
  REQUIRE(diag.n_errors() == 0);
  const Results r = run_case(d, diag);
  REQUIRE(r.axes != nullptr);
  CHECK(r.axes->n_speeds() == 2);
  CHECK(r.axes->n_headings() == 2);
  CHECK(r.axes->n_frequencies() == 5);
  CHECK(r.coefficients.axes == r.axes);
  CHECK(r.wave_loads.axes == r.axes);
  CHECK(r.rao.axes == r.axes);
  REQUIRE(!r.structural_loads.empty());
  CHECK(r.structural_loads.axes == r.axes);
  REQUIRE(!r.added_resistance.empty());
  CHECK(r.added_resistance.axes == r.axes);
  // omega_e = omega - k V cos mu [R815 ch.2.2], deep water k = omega^2/g, at V > 0 in head seas.
  const double v = r.axes->speeds_ms[1], w = r.axes->omegas[2], k = w * w / r.ship.g;
  CHECK(r.axes->encounter_frequency(1, 0, 2) == doctest::Approx(w - k * v * std::cos(r.axes->headings_rad[0])));
}
