// Tests of HULL_FILE (deck/hull_import.cpp): XYZ and PDSTRIP hulls give the native deck's
// hydrostatics; bad hull files give errors located in the hull file.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "ch02_ship/ch02_ship.hpp"
#include "deck/hull_import.hpp"
#include "deck/parse.hpp"

using namespace seastrip;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("seastrip_hull_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

void write(const fs::path& p, const std::string& text) {
  std::ofstream f(p, std::ios::binary);
  f << text;
}

/// The barge of decks/barge without its STATION cards.
std::string barge_head() {
  return "LPP 100\nBREADTH 20\nDRAUGHT 5\nDEPTH 8\nKG 6\nGYRADII 7 25 25\nSPEEDS MS 0\nOMEGA 0.5\n";
}

void check_same_hydrostatics(const ch02::Hydrostatics& a, const ch02::Hydrostatics& b) {
  CHECK(a.volume == doctest::Approx(b.volume).epsilon(1e-12));
  CHECK(a.lcb == doctest::Approx(b.lcb).epsilon(1e-12));
  CHECK(a.kb == doctest::Approx(b.kb).epsilon(1e-12));
  CHECK(a.waterplane_area == doctest::Approx(b.waterplane_area).epsilon(1e-12));
  CHECK(a.it == doctest::Approx(b.it).epsilon(1e-12));
  CHECK(a.il == doctest::Approx(b.il).epsilon(1e-12));
  CHECK(a.gm_t == doctest::Approx(b.gm_t).epsilon(1e-12));
  CHECK(a.gm_l == doctest::Approx(b.gm_l).epsilon(1e-12));
}

ch02::Hydrostatics native_barge() {
  Diagnostics diag;
  const auto d = deck::read_deck(SEASTRIP_SOURCE_DIR "/decks/barge/barge.dat", diag);
  REQUIRE(diag.n_errors() == 0);
  return ch02::build_ship(d, diag).hydrostatics;
}

}  // namespace

TEST_CASE("hull import: the XYZ table of decks/barge_xyz gives the native barge's hydrostatics") {
  Diagnostics diag;
  const auto d = deck::read_deck(SEASTRIP_SOURCE_DIR "/decks/barge_xyz/barge_xyz.dat", diag);
  INFO(diag.render());
  REQUIRE(diag.n_errors() == 0);
  REQUIRE(d.stations.size() == 21);
  // both sides given: |y| taken, duplicates dropped, keel upward, flat bottom from the centre line
  REQUIRE(d.stations[3].points.size() == 4);
  CHECK(d.stations[3].points[0].y == 0.0);
  CHECK(d.stations[3].points[1].y == 10.0);
  CHECK(d.stations[3].points[1].z == 0.0);
  CHECK(d.stations[3].points[3].z == 8.0);
  CHECK(d.stations[3].loc.file.find("barge_points.xyz") != std::string::npos);
  CHECK(d.stations[3].loc.line > 0);
  check_same_hydrostatics(ch02::build_ship(d, diag).hydrostatics, native_barge());
}

TEST_CASE("hull import: a PDSTRIP file (Z_DOWN, from the waterline) gives the native barge's hydrostatics") {
  std::string pd = "21 T   # sections, symmetric\n";
  for (int i = 0; i <= 20; ++i) {
    pd += std::to_string(5 * i) + " 4\n";
    pd += "0 5  10 5\n10 0  10 -3\n";  // z down from the waterline: keel at 5, deck at -3
  }
  const fs::path p = scratch("barge_pdstrip.txt");
  write(p, pd);
  Diagnostics diag;
  const auto d = deck::read_deck_from_text(scratch("pd.dat").string(),
                                           barge_head() + "HULL_FILE PDSTRIP " + p.string() + " Z_DOWN\n", diag);
  INFO(diag.render());
  REQUIRE(diag.n_errors() == 0);
  REQUIRE(d.stations.size() == 21);
  CHECK(d.stations[0].points.front().z == 0.0);
  CHECK(d.stations[0].points.back().z == 8.0);
  check_same_hydrostatics(ch02::build_ship(d, diag).hydrostatics, native_barge());

  // the same file with z up: keel at the base line
  std::string up = "21 1\n";
  for (int i = 0; i <= 20; ++i) up += std::to_string(5 * i) + " 4 0 0 10 0 10 5 10 8\n";
  const fs::path q = scratch("barge_pdstrip_up.txt");
  write(q, up);
  Diagnostics diag2;
  const auto d2 = deck::read_deck_from_text(scratch("pd2.dat").string(),
                                            barge_head() + "HULL_FILE PDSTRIP " + q.string() + "\n", diag2);
  REQUIRE(diag2.n_errors() == 0);
  check_same_hydrostatics(ch02::build_ship(d2, diag2).hydrostatics, native_barge());
}

TEST_CASE("hull import: bad hull files give errors at the hull file's line and column") {
  {
    Diagnostics diag;
    const auto st = deck::import_hull("bad.xyz", "# x y z\n0 0 0\n0 10 5.0x\n0 10 8 9\n", deck::HullFormat::xyz,
                                      deck::HullZ::up, diag);
    REQUIRE(diag.n_errors() == 2);
    const auto& e0 = diag.all()[0];
    CHECK(e0.where.file == "bad.xyz");
    CHECK(e0.where.line == 3);
    CHECK(e0.where.column == 6);
    CHECK(e0.message.find("z must be a number") != std::string::npos);
    CHECK(diag.all()[1].where.line == 4);
    CHECK(diag.all()[1].where.column == 8);
    CHECK(diag.render().find("bad.xyz:3:6: error:") != std::string::npos);
  }
  {
    Diagnostics diag;
    deck::import_hull("bad.pd", "2 T\n0 3\n0 0 1 0 1 1\n10 3\n0 0 1 0\n", deck::HullFormat::pdstrip,
                      deck::HullZ::up, diag);
    REQUIRE(diag.n_errors() == 1);
    CHECK(diag.all()[0].where.line == 5);
    CHECK(diag.all()[0].message.find("announces 3 points") != std::string::npos);
  }
  {
    Diagnostics diag;
    deck::import_hull("bad.pd", "2 maybe\n", deck::HullFormat::pdstrip, deck::HullZ::up, diag);
    REQUIRE(diag.n_errors() == 1);
    CHECK(diag.all()[0].where.line == 1);
    CHECK(diag.all()[0].where.column == 3);
  }
  {
    // a hull-file station below the waterline is caught by the deck checks, located in the file
    const fs::path p = scratch("low.xyz");
    write(p, "0 0 0\n0 10 8\n50 0 0\n50 10 4\n100 0 0\n100 10 8\n");
    Diagnostics diag;
    deck::read_deck_from_text(scratch("low.dat").string(), barge_head() + "HULL_FILE XYZ " + p.string() + "\n", diag);
    REQUIRE(diag.n_errors() >= 1);
    CHECK(diag.all()[0].where.file == p.string());
    CHECK(diag.all()[0].where.line == 4);
  }
  {
    Diagnostics diag;
    deck::read_deck_from_text("t.dat", barge_head() + "HULL_FILE XYZ no_such_file.xyz\n", diag);
    REQUIRE(diag.n_errors() >= 1);
    CHECK(diag.all()[0].message.find("HULL_FILE: cannot open") != std::string::npos);
    CHECK(diag.all()[0].where.line == 9);
  }
  {
    Diagnostics diag;
    deck::read_deck_from_text("t.dat", barge_head() + "HULL_FILE XYZ a.xyz\nSTATION 0 0 0 1 1\n", diag);
    REQUIRE(diag.n_errors() >= 1);
    CHECK(diag.all()[0].message.find("HULL_FILE and STATION") != std::string::npos);
  }
}
