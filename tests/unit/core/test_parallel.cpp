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

// (ch.3's table across thread counts: tests/unit/ch03_potential_2d/test_section_table.cpp)
