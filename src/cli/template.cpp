#include "cli/template.hpp"

#include <fmt/format.h>

#include "deck/keywords.hpp"

namespace seastrip::cli {

std::string starter_deck() {
  std::string out =
      "# seastrip starter deck (seastrip template). One card per line: a KEYWORD and its values.\n"
      "# '#' or '!' starts a comment; a line starting with a number continues the previous card.\n"
      "# Axes: x forward of the aft perpendicular, y to port (half-breadths), z up from the base line.\n"
      "#\n# Keywords this version understands (see manual/deck_reference.md):\n";
  for (const auto& k : deck::keyword_table()) {
    out += fmt::format("#   {:<44} [{}] default {}\n", k.syntax, k.units, deck::default_description(k));
  }
  out +=
      "#\n"
      "TITLE    Starter deck: a 60 m hull with a V-bottom, replace with your ship\n"
      "DENSITY  1025.0                 # [kg/m^3]\n"
      "GRAVITY  9.81                   # [m/s^2]\n"
      "LPP      60.0                   # [m], x = 0 at the AP\n"
      "BREADTH  10.0                   # [m]\n"
      "DRAUGHT  3.0                    # [m]\n"
      "DEPTH    5.0                    # [m]\n"
      "KG       3.5                    # [m] above the base line\n"
      "GYRADII  3.5 15.0 15.0          # k_xx k_yy k_zz [m]\n"
      "SPEEDS   KNOTS 0 10             # or MS, or FROUDE\n"
      "HEADINGS 180 135 90             # [deg], 180 = head seas\n"
      "LAMBDA_L 0.5 0.75 1.0 1.25 1.5 2.0 3.0   # wave lengths / L_pp (or OMEGA, OMEGA_RANGE)\n"
      "# STATION x   then (half-breadth, height) pairs from the keel upwards [m]\n";
  for (int i = 0; i <= 10; ++i) {
    const double x = 6.0 * i;
    const double xi = 2.0 * x / 60.0 - 1.0;
    const double f = 1.0 - 0.9 * xi * xi * xi * xi;  // fuller amidships, fine ends
    out += fmt::format("STATION {:5.1f}   0.0 0.0  {:.3f} 0.5  {:.3f} 1.5  {:.3f} 3.0  {:.3f} 5.0\n", x, 3.0 * f,
                       4.5 * f, 5.0 * f, 5.0 * f);
  }
  return out;
}

}  // namespace seastrip::cli
