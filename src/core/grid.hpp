// core/grid.hpp — the loop axes of a run: speeds, headings and wave frequencies.
// Every multi-dimensional result is indexed through these, so that the physics loops and the
// report loops cannot drift apart.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace seastrip {

struct SpeedGrid {
  std::vector<double> speeds_ms;   ///< ship speeds [m/s]
  std::vector<double> froude;      ///< Froude numbers V/sqrt(g Lpp) [-], same order
  std::vector<double> as_given;    ///< the speeds as the deck gave them, in given_unit, same order
  std::string given_unit = "m/s";  ///< the deck's unit: "kn", "m/s" or "Fn"
  [[nodiscard]] std::size_t size() const { return speeds_ms.size(); }
};

struct HeadingGrid {
  std::vector<double> headings_rad;  ///< wave heading mu [rad]; 180 deg = head seas
  [[nodiscard]] std::size_t size() const { return headings_rad.size(); }
};

struct FrequencyGrid {
  std::vector<double> omegas;  ///< circular wave frequencies omega [rad/s], increasing
  [[nodiscard]] std::size_t size() const { return omegas.size(); }
};

}  // namespace seastrip
