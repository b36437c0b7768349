// Tests of ch.11's own frequency grid (guards issue 17: irregular-sea results that depended on the
// deck's frequency step by 20-75 % for a lightly damped roll resonance).
//
// Tolerances:
//  * Grid independence through the pipeline: the issue asks for the same significant amplitudes
//    within 1 % for deck steps 0.05 ... 0.005 rad/s (before the fix: 75 % for the moderate sea's
//    roll). 1 % of 2 sqrt(m0) is 2 % of m0, so the check also allows for the roll linearisation
//    iterated to its tolerance (1e-3 relative) at each step.
//  * Single-degree-of-freedom oscillator in white noise: sigma^2 = pi S0 omega_n / (4 zeta) on
//    [0, inf) [e.g. Newland 1993, ch.7]; the parts outside the integrated range [a, b] are taken off
//    with their leading terms, a (1 + (2 - 4 zeta^2) a^2 / (3 omega_n^2)) below a and
//    omega_n^4 / (3 b^3) above b (next terms < 1e-5 of sigma^2 here). Asked: 0.5 % from a deck
//    step of 0.25 rad/s, 12 half-widths of the peak.
#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <limits>

#include "ch11_statistics/ch11_statistics.hpp"
#include "core/constants.hpp"
#include "core/dof.hpp"
#include "deck/parse.hpp"
#include "pipeline.hpp"

using namespace seastrip;

namespace {

std::string read_file(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error("cannot read " + path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

/// decks/series60_seastates at zero speed in beam seas with the given frequency step (the issue's table).
Results series60_beam(double step) {
  std::string text = read_file(std::string(SEASTRIP_SOURCE_DIR) + "/decks/series60_seastates/series60_seastates.dat");
  text = std::regex_replace(text, std::regex("\nSPEEDS[^\n]*"), "\nSPEEDS KNOTS 0");
  text = std::regex_replace(text, std::regex("\nHEADINGS[^\n]*"), "\nHEADINGS 90");
  text = std::regex_replace(text, std::regex("\nOMEGA_RANGE[^\n]*"), fmt::format("\nOMEGA_RANGE 0.20 1.40 {}", step));
  Diagnostics diag;
  const deck::Deck d = deck::read_deck_from_text("series60_beam.dat", text, diag);
  if (diag.n_errors() > 0) throw std::runtime_error(diag.render());
  return run_case(d, diag);
}

}  // namespace

TEST_CASE("ch11 grid: series60 in beam seas gives the same statistics for every deck step (issue 17)") {
  const std::vector<std::string> responses = {"roll",
                                              "heave",
                                              "pitch",
                                              "roll_velocity",
                                              "roll_acceleration",
                                              "bow_deck.z_acceleration",
                                              "bow_deck.relative_motion",
                                              "keel_slam.relative_motion"};
  std::map<std::string, double> ref;  // response @ sea -> significant amplitude at step 0.005
  const Results fine = series60_beam(0.005);
  REQUIRE(fine.spectra.size() == 3);
  for (const auto& e : fine.statistics.responses) {
    ref[e.response + "@" + std::to_string(e.sea_state)] = e.stats.significant_amplitude;
    // the grid check of the finest deck: below the warning level for the responses of the issue
    for (const auto& r : responses)
      if (e.response == r) {
        CAPTURE(r);
        CHECK(e.stats.grid_change >= 0.0);
        CHECK(e.stats.grid_change < ch11::grid_warning_level);
      }
  }
  for (double step : {0.05, 0.025, 0.01}) {
    const Results r = series60_beam(step);
    std::size_t n = 0;
    for (const auto& e : r.statistics.responses)
      for (const auto& name : responses)
        if (e.response == name) {
          CAPTURE(step);
          CAPTURE(name);
          CAPTURE(e.sea_state);
          const double want = ref.at(name + "@" + std::to_string(e.sea_state));
          REQUIRE(want > 0.0);
          CHECK(std::abs(e.stats.significant_amplitude / want - 1.0) < 0.01);
          ++n;
        }
    CHECK(n == 3 * responses.size());
  }
}

TEST_CASE("ch11 grid: a single-degree-of-freedom oscillator in white noise from a coarse deck grid") {
  const double wn = 0.5, zeta = 0.02, s0 = 1.0, a = 0.05, b = 5.0;
  // |H|^2 = 1 / ((1 - r^2)^2 + (2 zeta r)^2), r = omega / omega_n
  auto h = [&](double w) {
    const double r = w / wn;
    return 1.0 / std::sqrt((1.0 - r * r) * (1.0 - r * r) + 4.0 * zeta * zeta * r * r);
  };
  ch10::SeaStateSpec spec;
  spec.name = "white";
  spec.kind = ch10::SpectrumKind::table;
  spec.table_omegas = {0.01, 10.0};
  spec.table_density = {s0, s0};
  std::vector<double> deck;
  for (double w = a; w <= b + 1e-9; w += 0.25) deck.push_back(w);
  deck.back() = b;
  const ch10::WaveSpectrum sea = ch10::wave_spectrum(spec, deck);
  const ch11::Water water{9.81, std::numeric_limits<double>::infinity()};
  const double exact = s0 * (pi * wn / (4.0 * zeta) - a * (1.0 + (2.0 - 4.0 * zeta * zeta) * a * a / (3.0 * wn * wn)) -
                             std::pow(wn, 4) / (3.0 * b * b * b));
  auto m0_on = [&](const std::vector<double>& omegas) {
    ch11::TransferFunction tf;
    tf.response = std::string("sdof");
    tf.unit = std::string("m/m");
    tf.headings_rad = {pi / 2.0};
    tf.omegas = omegas;
    for (double w : omegas) tf.amplitude.push_back(h(w));  // the "solve" at each frequency of the grid
    return ch11::response_statistics(tf, 0, sea, water).moments.m0;
  };
  // The program's grid: the deck's points and the cluster around the (here known) resonance.
  const ch11::FrequencyPlan plan = ch11::frequency_plan(deck, {{Dof::roll, wn, zeta}}, 0.0, pi / 2.0, water, 0.0);
  std::vector<double> base, check = plan.omegas;
  for (std::size_t i = 0; i < plan.omegas.size(); ++i)
    if (plan.in_base[i]) base.push_back(plan.omegas[i]);
  CHECK(base.size() < check.size());
  CHECK(m0_on(base) == doctest::Approx(exact).epsilon(5e-3));
  CHECK(m0_on(check) == doctest::Approx(exact).epsilon(5e-3));
  // The deck's points alone (the old way) are far off: the defect this grid removes.
  CHECK(std::abs(m0_on(deck) / exact - 1.0) > 0.05);
}

TEST_CASE("ch11 grid: following seas put the omega_e = 0, band-edge and turning-point frequencies on the grid") {
  const ch11::Water water{9.81, std::numeric_limits<double>::infinity()};
  std::vector<double> deck;
  for (int i = 0; i <= 24; ++i) deck.push_back(0.2 + 0.05 * i);
  const double v = 8.0, mu = 0.0, band = 0.1;  // following seas: omega_e = omega - omega^2 V / g
  const ch11::FrequencyPlan plan = ch11::frequency_plan(deck, {}, v, mu, water, band);
  auto has = [&](double w) {
    for (double x : plan.omegas)
      if (std::abs(x - w) < 1e-6) return true;
    return false;
  };
  const double g = 9.81;
  CHECK(has(g / v));                                                        // omega_e = 0
  CHECK(has(g / (2.0 * v)));                                                // turning point, omega_e = g / (4 V)
  CHECK(has((1.0 + std::sqrt(1.0 - 4.0 * v * band / g)) * g / (2.0 * v)));  // omega_e = +band, above omega*
  CHECK(has((1.0 + std::sqrt(1.0 + 4.0 * v * band / g)) * g / (2.0 * v)));  // omega_e = -band
  for (double w : deck) CHECK(has(w));                                      // the deck's points stay
}

TEST_CASE("ch11 grid: the plotted response spectra integrate to the printed m0 (issue 17)") {
  // The plots (report/plots.cpp) draw ch11::plotted_spectrum; before issue 17 they squared an |H|
  // interpolated on the deck's frequencies with the regular-wave roll, another curve than the one
  // whose moments were printed. Long-crested: the same density on the same nodes, so the trapezoid
  // of the plotted curve is m0 to rounding (1e-12 relative).
  const Results r = series60_beam(0.05);
  const ch11::Water water{r.ship.g, r.conditions.water_depth};
  REQUIRE(r.statistics.spectra.size() == 3);
  for (const auto& rec : r.statistics.spectra)
    for (Dof d : {Dof::heave, Dof::roll, Dof::pitch}) {
      const ch11::ResponseSpectrum sp = ch11::plotted_spectrum(rec, d, r.spectra[rec.sea_state], water);
      double m0 = 0.0;
      for (std::size_t i = 1; i < sp.omegas.size(); ++i)
        m0 += 0.5 * (sp.density[i] + sp.density[i - 1]) * (sp.omegas[i] - sp.omegas[i - 1]);
      const ch11::StatisticsEntry* e = nullptr;
      for (const auto& s : r.statistics.responses)
        if (s.sea_state == rec.sea_state && s.response == name(d)) e = &s;
      REQUIRE(e != nullptr);
      CAPTURE(rec.sea_state);
      CAPTURE(name(d));
      CHECK(m0 == doctest::Approx(e->stats.moments.m0).epsilon(1e-12));
    }
}
