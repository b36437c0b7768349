// The keyword table is the single source of the defaults (guards issue 20, "The keyword table as the
// single source of truth"): every declared default, given as a card, runs exactly like the deck without
// that card. Before the table declared typed defaults, the documented OMEGA default ("0.2 to 2.0 step
// 0.1 (scaled)") was not what the program did (30 frequencies from lambda/L = 3 to 0.3).
#include <doctest/doctest.h>

#include <cctype>
#include <string>
#include <vector>

#include "deck/keywords.hpp"
#include "deck/parse.hpp"
#include "pipeline.hpp"
#include "report/report.hpp"

using namespace seastrip;

namespace {

// A small box barge that gives none of the cards with a default (OUTPUT all: every part and the
// ch.8 loads are computed, so TORSION_AXIS and the others reach a file).
std::string base_deck() {
  std::string s =
      "LPP 40\nBREADTH 8\nDRAUGHT 2\nDEPTH 4\nKG 3\nOUTPUT all\nPOINT bow 38 0 4\nPOINT forefoot 36 0 0.5\n"
      "SPECTRUM sea JONSWAP 2 7\n";
  for (int i = 0; i <= 4; ++i) {
    s += "STATION ";
    s += std::to_string(10 * i);
    s += " 0 0 4 0 4 2 4 4\n";
  }
  return s;
}

std::vector<report::OutputFile> outputs(const std::string& text, std::string& problems) {
  Diagnostics diag;
  const deck::Deck d = deck::read_deck_from_text("box.dat", text, diag);
  if (diag.n_errors() != 0) {
    problems = diag.render();
    return {};
  }
  const Results r = run_case(d, diag);
  report::ReportOptions opt;
  opt.reproducible = true;
  opt.deck_name = "box";
  return report::render_outputs(r, d, diag, opt);
}

}  // namespace

TEST_CASE("deck: every declared default given as a card runs exactly like the deck without the card") {
  const std::string base = base_deck();
  std::string problems;
  const auto without = outputs(base, problems);
  REQUIRE_MESSAGE(problems.empty(), problems);
  Diagnostics diag;
  const deck::Deck d = deck::read_deck_from_text("box.dat", base, diag);
  int tested = 0;
  for (const auto& k : deck::keyword_table()) {
    const std::string value = deck::default_text_for(k, d);
    if (value.empty()) continue;
    ++tested;
    CAPTURE(k.name);
    CAPTURE(value);
    std::string text = base;
    text += k.name;
    text += ' ';
    text += value;
    text += '\n';
    const auto with = outputs(text, problems);
    REQUIRE_MESSAGE(problems.empty(), problems);
    REQUIRE(with.size() == without.size());
    for (std::size_t i = 0; i < with.size(); ++i) {
      CAPTURE(with[i].name);
      REQUIRE(with[i].name == without[i].name);
      // The text report echoes the deck (one card more); every other file must be identical.
      if (with[i].name.ends_with(".out")) continue;
      CHECK(with[i].content == without[i].content);
    }
  }
  // The defaults declared today: DENSITY GRAVITY GYRADII SURGE_METHOD SECTION_METHOD CLOSE_FIT_PANELS
  // ROLL_DAMPING ROLL_AMPLITUDE SPEEDS END_TERMS STRIP_THEORY HEADINGS OMEGA WATER_DEPTH ORBITAL_VELOCITY
  // WAVE_FORCES FREE_MODES TORSION_AXIS SPREADING SWELL_UP SLAM_THRESHOLD SLAM_VELOCITY.
  CHECK(tested == 22);
}

TEST_CASE("deck: the deck reference's defaults come from the declarations") {
  const std::string md = deck::deck_reference_markdown();
  // The OMEGA default is what the program does (it said "0.2 to 2.0 step 0.1 (scaled)").
  CHECK(md.find("0.2 to 2.0 step 0.1") == std::string::npos);
  CHECK(md.find("30 values evenly spaced in omega from lambda/L_pp = 3 to lambda/L_pp = 0.3") != std::string::npos);
  CHECK(md.find("| 0.35 B, 0.25 L_pp, 0.25 L_pp |") != std::string::npos);
  // Limits are printed from the declared ranges.
  CHECK(md.find("rho between 500 and 2000 kg/m^3") != std::string::npos);
}

TEST_CASE("deck: the table is ordered by chapter") {
  auto rank = [](std::string_view ch) {
    if (ch == "all") return 0;
    if (ch == "report") return 99;
    return std::stoi(std::string(ch.substr(3)));  // "ch.4/7" -> 4
  };
  int last = 0;
  for (const auto& k : deck::keyword_table()) {
    CAPTURE(k.name);
    CHECK(rank(k.chapter) >= last);
    last = rank(k.chapter);
  }
}

TEST_CASE("deck: a choice card's syntax lists exactly its declared choices") {
  for (const auto& k : deck::keyword_table()) {
    if (k.pattern != deck::Pattern::choice) continue;
    std::string syntax = std::string(k.name) + " <";
    for (std::size_t i = 0; i < k.choices.size(); ++i) {
      if (i > 0) syntax += '|';
      for (char ch : k.choices[i]) syntax += static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
    }
    syntax += '>';
    CHECK(k.syntax == syntax);
  }
}
