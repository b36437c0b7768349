// tests/unit/ch03_potential_2d/semicircle_reference.hpp — the published semicircle data the ch.3
// tests of both 2-D methods (multipoles, close-fit) read, and the one comparison they share.
#pragma once

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace seastrip::test {

/// Rows of a CSV file of tests/data below its '#' header lines and the column-name line (returned
/// in `columns`).
inline std::vector<std::vector<std::string>> read_csv(const std::string& name, std::vector<std::string>& columns) {
  std::ifstream in(std::string(SEASTRIP_TEST_DATA) + "/" + name);
  REQUIRE_MESSAGE(in.good(), "cannot open " << name);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    if (header) {
      columns = cells;
      header = false;
    } else {
      rows.push_back(cells);
    }
  }
  return rows;
}

/// The semicircle sway curves of Vugts (1968), digitised from his figures (about +-0.02 in
/// ordinate AND abscissa, w* = omega sqrt(R/g)), against value(quantity, w*) for the quantities
/// a22_star, b22_star, Abar_sway: |computed - digitised| <= 0.03 + 0.02 |d value/d w*| (ordinate
/// error plus the abscissa error through the local slope, the slope from our own curve).
inline void check_vugts_semicircle_sway(const std::function<double(const std::string&, double)>& value,
                                        const std::string& label) {
  std::vector<std::string> columns;
  const auto rows = read_csv("semicircle_sway_heave_vugts1968_digitised.csv", columns);
  std::map<std::string, double> worst;
  int n = 0;
  for (const auto& row : rows) {
    if (row[1] != "analytical") continue;
    const std::string& q = row[2];
    if (q != "a22_star" && q != "b22_star" && q != "Abar_sway") continue;
    const double ws = std::stod(row[3]), ref = std::stod(row[4]);
    if (ws < 0.05) continue;  // w* -> 0: sway limits only
    const double h = 0.01;
    const double slope = (value(q, ws + h) - value(q, ws - h)) / (2.0 * h);
    const double v = value(q, ws);
    CAPTURE(q);
    CAPTURE(ws);
    CHECK(std::fabs(v - ref) <= 0.03 + 0.02 * std::fabs(slope));
    worst[q] = std::max(worst[q], std::fabs(v - ref));
    ++n;
  }
  CHECK(n >= 80);
  for (const auto& entry : worst)
    MESSAGE(label << " Vugts " << entry.first << ": largest absolute difference " << entry.second);
}

}  // namespace seastrip::test
