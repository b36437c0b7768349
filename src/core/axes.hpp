// core/axes.hpp — the one set of loop axes every result of a run is indexed by (issue 19 item 5):
// speeds, headings, wave frequencies, their wave numbers and the encounter frequency of every
// (speed, heading, wave frequency). Made once (ch02::make_axes, from the deck's conditions) and
// shared, immutable, by ch.5's coefficients, ch.6's loads, ch.7's motions, ch.8's loads and ch.9's
// added resistance: a result holds a std::shared_ptr<const Axes> and never a copy, so that the
// physics loops and the report loops cannot drift apart. Axes::check() is the one shape check.
#pragma once

#include <cstddef>
#include <memory>
#include <utility>
#include <vector>

#include "core/error.hpp"

namespace seastrip {

struct Axes {
  std::vector<double> speeds_ms;     ///< ship speeds V [m/s]
  std::vector<double> froude;        ///< Froude numbers V/sqrt(g L_pp) [-], per speed
  std::vector<double> headings_rad;  ///< wave headings mu [rad]; 180 deg = head seas
  std::vector<double> omegas;        ///< circular wave frequencies omega [rad/s], increasing
  std::vector<double> wave_numbers;  ///< k per omega [rad/m] (dispersion relation at the run's depth)
  std::vector<double> omega_e;       ///< signed encounter frequency omega - k V cos mu [flat(s, h, w)] [rad/s]

  [[nodiscard]] std::size_t n_speeds() const { return speeds_ms.size(); }
  [[nodiscard]] std::size_t n_headings() const { return headings_rad.size(); }
  [[nodiscard]] std::size_t n_frequencies() const { return omegas.size(); }
  /// Number of (speed, heading, wave frequency) cases.
  [[nodiscard]] std::size_t size() const { return n_speeds() * n_headings() * n_frequencies(); }
  /// The one flat index of every [speed][heading][frequency] array of the results.
  [[nodiscard]] std::size_t flat(std::size_t s, std::size_t h, std::size_t w) const {
    return (s * n_headings() + h) * n_frequencies() + w;
  }
  [[nodiscard]] double encounter_frequency(std::size_t s, std::size_t h, std::size_t w) const {
    return omega_e[flat(s, h, w)];
  }

  /// The one shape check: Froude numbers per speed, wave numbers per frequency, omega_e per case.
  void check() const {
    SEASTRIP_ASSERT(froude.size() == speeds_ms.size() && wave_numbers.size() == omegas.size() &&
                        omega_e.size() == size(),
                    "Axes: froude per speed, wave numbers per frequency, omega_e per (speed, heading, frequency)");
  }
  /// Checked and frozen: the form in which results hold the axes.
  [[nodiscard]] static std::shared_ptr<const Axes> share(Axes axes) {
    axes.check();
    return std::make_shared<const Axes>(std::move(axes));
  }
  /// The axes of a result that has none (default-constructed, or a chapter not run): all empty.
  [[nodiscard]] static const std::shared_ptr<const Axes>& none() {
    static const std::shared_ptr<const Axes> empty = std::make_shared<const Axes>();
    return empty;
  }
  /// The sub-axes of ONE speed and some of the headings (ch.8 / ch.9 of a ch07::CaseSelection),
  /// in the order given.
  [[nodiscard]] Axes select(std::size_t speed, const std::vector<std::size_t>& headings) const {
    SEASTRIP_ASSERT(speed < n_speeds(), "Axes::select: speed index out of range");
    Axes out;
    out.speeds_ms = {speeds_ms[speed]};
    out.froude = {froude[speed]};
    out.omegas = omegas;
    out.wave_numbers = wave_numbers;
    for (std::size_t h : headings) {
      SEASTRIP_ASSERT(h < n_headings(), "Axes::select: heading index out of range");
      out.headings_rad.push_back(headings_rad[h]);
      for (std::size_t w = 0; w < n_frequencies(); ++w) out.omega_e.push_back(encounter_frequency(speed, h, w));
    }
    return out;
  }
};

/// How results hold the axes: shared, immutable, never null (Axes::none() when a result is empty).
using SharedAxes = std::shared_ptr<const Axes>;

}  // namespace seastrip
