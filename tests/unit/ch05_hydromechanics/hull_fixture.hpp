// Shared by the ch05-ch07 tests: hulls built in memory from deck text (analytic offsets).
#pragma once

#include <cmath>
#include <string>

#include <fmt/format.h>

#include "ch02_ship/ch02_ship.hpp"
#include "ch03_potential_2d/ch03_potential_2d.hpp"
#include "ch05_hydromechanics/ch05_hydromechanics.hpp"
#include "core/diagnostics.hpp"
#include "deck/parse.hpp"

namespace seastrip::test {

/// Wigley hull y/(B/2) = (1 - zeta^2)(1 - xi^2)(1 + 0.2 xi^2) (Journee 1992), 21 stations,
/// 11 waterlines; `extra` is appended (KG, FREE_MODES, SPEEDS, HEADINGS, OMEGA/LAMBDA_L ...).
/// `intervals` equal station intervals (20: the 21 stations of wigley_deck).
inline std::string wigley_deck_stations(double L, double B, double T, int intervals, const std::string& extra) {
  std::string d = fmt::format("TITLE wigley\nDENSITY 1000\nLPP {}\nBREADTH {}\nDRAUGHT {}\n", L, B, T);
  for (int i = 0; i <= intervals; ++i) {
    const double x = L * i / static_cast<double>(intervals);
    const double xi = 2.0 * x / L - 1.0;
    d += fmt::format("STATION {:.6f}", x);
    for (int j = 0; j <= 10; ++j) {
      const double z = T * j / 10.0;
      const double zeta = 1.0 - z / T;
      const double y = 0.5 * B * (1.0 - zeta * zeta) * (1.0 - xi * xi) * (1.0 + 0.2 * xi * xi);
      d += fmt::format(" {:.8f} {:.8f}", y, z);
    }
    d += "\n";
  }
  return d + extra;
}
inline std::string wigley_deck(double L, double B, double T, const std::string& extra) {
  return wigley_deck_stations(L, B, T, 20, extra);
}

/// Rectangular barge (transom ends) with n stations.
inline std::string box_deck(double L, double B, double T, int n, const std::string& extra) {
  std::string d = fmt::format("TITLE box\nLPP {}\nBREADTH {}\nDRAUGHT {}\n", L, B, T);
  for (int i = 0; i < n; ++i)
    d += fmt::format("STATION {:.6f} 0 0 {} 0 {} {}\n", L * i / (n - 1.0), 0.5 * B, 0.5 * B, T);
  return d + extra;
}

struct Case {
  ch02::Ship ship;
  ch02::Conditions conditions;
  std::vector<ch03::LewisForm> lewis;
};

inline Case make_case(const std::string& text) {
  Diagnostics diag;
  const deck::Deck d = deck::read_deck_from_text("test.dat", text, diag);
  if (diag.n_errors() > 0) throw std::runtime_error(diag.render());
  Case c{ch02::build_ship(d, diag), {}, {}};
  c.conditions = ch02::build_conditions(d, c.ship, diag);
  c.lewis = ch03::lewis_forms(c.ship, diag);
  return c;
}

/// ch.3's table over the encounter frequencies ch.5 reads for the case (what the run's table
/// covers at least).
inline ch03::SectionTable table_for(const Case& c, const ch03::TableOptions& options = {}) {
  Diagnostics diag;
  return ch03::SectionTable(c.ship, c.lewis, ch05::encounter_range(c.ship, c.conditions, {}), options, diag);
}

}  // namespace seastrip::test
