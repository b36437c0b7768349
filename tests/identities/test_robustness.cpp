// Numerical robustness sweep (reliability): every deck at extreme but legal inputs completes with
// finite numbers in every output, or stops with a CalcError that names the chapter and where.
// render_outputs throws on any non-finite number, so a successful render proves there is none.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "deck/parse.hpp"
#include "pipeline.hpp"
#include "report/report.hpp"

using namespace seastrip;
namespace fs = std::filesystem;

namespace {

/// The deck's text without its condition cards, plus `extra` cards.
std::string variant(const fs::path& deck, const std::string& extra) {
  std::ifstream f(deck);
  std::string line, out;
  const std::vector<std::string> drop{"SPEEDS", "HEADINGS", "OMEGA", "OMEGA_RANGE", "LAMBDA_L", "WATER_DEPTH"};
  while (std::getline(f, line)) {
    std::string first = line.substr(0, line.find_first_of(" \t"));
    for (char& c : first) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    bool skip = false;
    for (const auto& d : drop) skip = skip || first == d;
    if (!skip) {
      out += line;
      out += '\n';
    }
  }
  out += extra;
  return out;
}

void run_variant(const fs::path& deck, const std::string& extra, const std::string& label) {
  INFO("deck " << deck.filename().string() << ", variant: " << label);
  Diagnostics diag;
  const auto d = deck::read_deck_from_text(deck.string(), variant(deck, extra), diag);
  REQUIRE_MESSAGE(diag.n_errors() == 0, diag.render());
  try {
    const Results r = run_case(d, diag);
    report::ReportOptions opt;
    opt.reproducible = true;
    opt.deck_name = "sweep";
    const auto files = report::render_outputs(r, d, diag, opt);  // throws on NaN/Inf
    CHECK(!files.empty());
  } catch (const CalcError& e) {
    // A numerical failure is allowed only as a clear, located error.
    const std::string msg = e.what();
    CHECK_MESSAGE(msg.find("ch.") != std::string::npos, msg);
    CHECK_MESSAGE(!e.where().chapter.empty(), msg);
  }
}

}  // namespace

TEST_CASE("identity: robustness sweep over every deck at extreme but legal conditions") {
  const fs::path decks = fs::path(SEASTRIP_SOURCE_DIR) / "decks";
  // GCC 12 warns falsely (-Wrestrict) on std::string operator+ chains: build texts with streams.
  std::ostringstream sweep;
  sweep << "SPEEDS FROUDE 0 0.25 0.5\nHEADINGS";
  for (int h = 0; h <= 360; h += 15) sweep << ' ' << h;
  const std::string long_to_short = "LAMBDA_L 0.1 0.2 0.35 0.5 0.75 1 1.5 2 3 5 10 20\n";
  sweep << '\n' << long_to_short;
  for (const auto& e : fs::directory_iterator(decks)) {
    if (!e.is_directory()) continue;
    const fs::path deck = e.path() / (e.path().filename().string() + ".dat");
    if (!fs::exists(deck)) continue;
    run_variant(deck, sweep.str(), "Fn to 0.5, all headings");
    // shallow water: depth 1.2 x draught, read from the deck's DRAUGHT card
    Diagnostics diag;
    const auto d = deck::read_deck(deck.string(), diag);
    REQUIRE(diag.n_errors() == 0);
    std::ostringstream depth;
    depth << "WATER_DEPTH " << 1.2 * d.draught.value << "\nSPEEDS FROUDE 0 0.3\nHEADINGS 180 90 0 45\n"
          << long_to_short;
    run_variant(deck, depth.str(), "water depth 1.2 T");
    // Frank close-fit sections instead of Lewis forms (SECTION_METHOD), at speed, several headings.
    // (kept small: a close-fit solve costs about a hundred multipole solves)
    run_variant(deck, "SECTION_METHOD CLOSE_FIT\nSPEEDS FROUDE 0.2\nHEADINGS 180 90\nLAMBDA_L 1\n",
                "close-fit sections");
  }
}
