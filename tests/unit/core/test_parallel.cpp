// Tests of the deterministic parallel loop (performance issue: results independent of threads).
#include <doctest/doctest.h>

#include <stdexcept>
#include <vector>

#include "ch02_ship/ch02_ship.hpp"
#include "ch03_potential_2d/ch03_potential_2d.hpp"
#include "core/error.hpp"
#include "core/parallel.hpp"

using namespace seastrip;

TEST_CASE("core: parallel_for visits every item once, for any thread count") {
  for (unsigned t : {1u, 2u, 3u, 8u}) {
    std::vector<int> hits(1001, 0);
    parallel_for(hits.size(), t, [&](std::size_t i) { hits[i] += 1; });
    for (int h : hits) CHECK(h == 1);
  }
  int calls = 0;
  parallel_for(0, 4, [&](std::size_t) { ++calls; });
  CHECK(calls == 0);
}

TEST_CASE("core: parallel_for re-throws the exception of the lowest failing item") {
  for (unsigned t : {1u, 2u, 4u}) {
    try {
      parallel_for(100, t, [&](std::size_t i) {
        if (i == 37 || i == 80) throw std::runtime_error("item " + std::to_string(i));
      });
      FAIL("no exception");
    } catch (const std::runtime_error& e) {
      CHECK(std::string(e.what()) == "item 37");
    }
  }
}

TEST_CASE("ch03: section coefficients are bit-identical for 1 and 2 threads") {
  std::vector<ch02::Section> sections;
  ch02::Ship ship;
  ship.rho = 1025;
  ship.g = 9.81;
  for (int i = 0; i < 7; ++i) {
    const double b = 2.0 + i;
    ship.sections.push_back(ch02::section_geometry(i, {{0, 0}, {0.5 * b, 0.3}, {0.5 * b, 2.0}}, 2.0));
  }
  Diagnostics d1, d2;
  const auto forms = ch03::lewis_forms(ship, d1);
  const std::vector<double> omegas{0.3, 0.6, 0.9, 1.2, 1.5};
  const auto a = ch03::section_coefficients(ship, forms, omegas, d1, 1);
  const auto b = ch03::section_coefficients(ship, forms, omegas, d2, 2);
  for (std::size_t i = 0; i < a.n_sections(); ++i)
    for (std::size_t j = 0; j < a.n_frequencies(); ++j) {
      CHECK(a.values[i][j].heave.added_mass == b.values[i][j].heave.added_mass);
      CHECK(a.values[i][j].sway.damping == b.values[i][j].sway.damping);
      CHECK(a.values[i][j].roll_sway_added_mass == b.values[i][j].roll_sway_added_mass);
    }
  CHECK(d1.render() == d2.render());
}
