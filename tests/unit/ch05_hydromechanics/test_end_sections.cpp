// ch05: the END_TERMS check of the end sections [R815 ch.5, end terms].
// guards issue 16 item 6: the Series 60 decks stop at the AP with a thin, deep section (a cruiser
// stern cut off) that END_TERMS ON silently treated as a dry transom (its Lewis area 4.2 x the real
// one; potential B44 at 15 kn x 7).
#include <doctest/doctest.h>

#include <fstream>
#include <sstream>

#include "ch05_hydromechanics/ch05_hydromechanics.hpp"
#include "hull_fixture.hpp"

using namespace seastrip;

namespace {
std::string series60_hull(const std::string& extra) {
  std::ifstream f(std::string(SEASTRIP_SOURCE_DIR) + "/decks/series60_cb080/series60_cb080.dat");
  std::stringstream s;
  s << f.rdbuf();
  const std::string t = s.str();
  return t.substr(0, t.find("SPEEDS")) + extra + "\n" + t.substr(t.find("STATION"));
}
int end_term_warnings(const std::string& deck, bool end_terms) {
  const auto c = test::make_case(deck);
  Diagnostics diag;
  ch05::Options o;
  o.end_terms = end_terms;
  (void)ch05::ship_coefficients(c.ship, c.lewis, test::table_for(c), c.conditions, o, diag);
  const std::string text = diag.render(1000);
  int n = 0;
  for (std::size_t at = text.find("as a dry transom"); at != std::string::npos;
       at = text.find("as a dry transom", at + 1))
    ++n;
  return n;
}
}  // namespace

TEST_CASE("ch05: END_TERMS ON warns for the cut-off Series 60 stern, not for a barge or a V transom") {
  const std::string speeds = "SPEEDS KNOTS 0 15\nHEADINGS 90\nOMEGA 0.5";
  // Series 60 AP: 3.2 m wide at the waterline, nothing below z = 6 m but the centre plane: clipped
  // Lewis form and keel 8 m below the waterline against a transom immersion of 1 m.
  const auto s60 = test::make_case(series60_hull(speeds));
  const auto checks = ch05::check_end_sections(s60.ship, s60.lewis);
  REQUIRE(checks.size() == 1);
  CHECK(checks[0].station == 0);
  CHECK(checks[0].clipped);
  CHECK(checks[0].deep_keel);
  CHECK(checks[0].transom_immersion == doctest::Approx(1.0).epsilon(1e-9));
  CHECK(end_term_warnings(series60_hull(speeds), true) == 1);
  CHECK(end_term_warnings(series60_hull(speeds), false) == 0);  // OFF: nothing treated as a transom
  CHECK(end_term_warnings(series60_hull("SPEEDS KNOTS 0\nHEADINGS 90\nOMEGA 0.5"), true) == 0);  // no speed
  // A box barge: rectangular transoms at both ends (ratio 1).
  CHECK(end_term_warnings(test::box_deck(100, 20, 5, 21, "KG 4\n" + speeds), true) == 0);
  // A wedge (V-shaped sections, a V transom at both ends): keel 2 x the transom immersion.
  std::string wedge = "TITLE wedge\nLPP 100\nBREADTH 20\nDRAUGHT 5\nKG 4\n";
  for (int i = 0; i <= 20; ++i) wedge += fmt::format("STATION {} 0 0 10 5\n", 5.0 * i);
  CHECK(ch05::check_end_sections(test::make_case(wedge + speeds).ship, test::make_case(wedge + speeds).lewis).empty());
  CHECK(end_term_warnings(wedge + speeds, true) == 0);
}
