// Tests of HULL_FILE (deck/hull_import.cpp): XYZ and PDStrip hulls give the native deck's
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

// The PDSTRIP tests write files the way PDStrip's documentation describes its section offset file:
// "nse sym tg", then per section "x nof ngap", the nof y values, the nof z values; PDStrip's input axes
// (x forward, y to port, z upward) with the origin K at the keel of the midship section, as PDStrip
// recommends. Only the submerged part is given (PDStrip's sections end at the waterline), which is all
// the hydrostatics at the draught see. Guards issue 18 item 1 (the old reader wanted "x n" and n pairs
// "y z": it refused these files).
TEST_CASE("hull import: a PDStrip offset file with half sections (sym = T) gives the native barge's hydrostatics") {
  std::string pd = "21 T 5.0\n";  // 21 sections, symmetric half sections, reference draught 5 m
  for (int i = 0; i <= 20; ++i) {
    pd += std::to_string(5 * i - 50) + ".0   3 0\n";  // x from K at midships, 3 points, no gaps
    pd += "0.0 10.0\n 10.0\n";                        // y values (this record spans two lines)
    pd += "2*0.0 5.0\n";                              // z values: keel, bilge, waterline ("2*" = twice)
  }
  const fs::path p = scratch("barge_pdstrip_half.txt");
  write(p, pd);
  Diagnostics diag;
  const auto d = deck::read_deck_from_text(scratch("pd.dat").string(),
                                           barge_head() + "HULL_FILE PDSTRIP " + p.string() + "\n", diag);
  INFO(diag.render());
  REQUIRE(diag.n_errors() == 0);
  CHECK(diag.n_warnings() == 0);
  REQUIRE(d.stations.size() == 21);
  // default x mapping: the aftmost section at the AP
  CHECK(d.stations.front().x == 0.0);
  CHECK(d.stations.back().x == 100.0);
  REQUIRE(d.stations[0].points.size() == 3);
  CHECK(d.stations[0].points[0].y == 0.0);
  CHECK(d.stations[0].points[1].y == 10.0);
  CHECK(d.stations[0].points[1].z == 0.0);
  CHECK(d.stations[0].points[2].z == 5.0);
  CHECK(d.stations[0].loc.line == 2);
  check_same_hydrostatics(ch02::build_ship(d, diag).hydrostatics, native_barge());
}

TEST_CASE("hull import: a PDStrip offset file with full sections (sym = F) and X_SHIFT gives the native barge") {
  // full sections from the waterline on starboard (y < 0) round the keel to the waterline on port;
  // no point on the centre line (the crossing is interpolated); logical written as .FALSE.
  std::string pd = "21 .FALSE. 5.0\n";
  for (int i = 0; i <= 20; ++i) {
    pd += std::to_string(5 * i - 50) + " 4 0\n";
    pd += "-10 -10 10 10\n5 0 0 5\n";
  }
  const fs::path p = scratch("barge_pdstrip_full.txt");
  write(p, pd);
  Diagnostics diag;
  const auto d = deck::read_deck_from_text(scratch("pdf.dat").string(),
                                           barge_head() + "HULL_FILE PDSTRIP " + p.string() + " X_SHIFT 50\n", diag);
  INFO(diag.render());
  REQUIRE(diag.n_errors() == 0);
  CHECK(diag.n_warnings() == 0);
  REQUIRE(d.stations.size() == 21);
  CHECK(d.stations.front().x == 0.0);
  CHECK(d.stations[10].x == 50.0);
  REQUIRE(d.stations[10].points.size() == 3);  // (0, 0) interpolated, (10, 0), (10, 5)
  CHECK(d.stations[10].points[0].y == 0.0);
  CHECK(d.stations[10].points[0].z == 0.0);
  CHECK(d.stations[10].points[2].y == 10.0);
  check_same_hydrostatics(ch02::build_ship(d, diag).hydrostatics, native_barge());

  // the y-list / z-list layout is not pairs: a section whose halves differ is named in a warning
  // (port half used): starboard half-breadth 9 m against 10 m on port
  Diagnostics diag2;
  deck::import_hull("asym.pd", "1 F 5\n0 4 0\n-9 -9 10 10\n5 0 0 5\n", deck::HullFormat::pdstrip, {}, diag2);
  REQUIRE(diag2.n_errors() == 0);
  REQUIRE(diag2.n_warnings() == 1);
  CHECK(diag2.all()[0].where.line == 2);
  CHECK(diag2.all()[0].message.find("differs from the port half by up to 1 m") != std::string::npos);
}

TEST_CASE("hull import: decks/barge_pdstrip (PDStrip's offset file, full sections, X_SHIFT) is the native barge") {
  Diagnostics diag;
  const auto d = deck::read_deck(SEASTRIP_SOURCE_DIR "/decks/barge_pdstrip/barge_pdstrip.dat", diag);
  INFO(diag.render());
  REQUIRE(diag.n_errors() == 0);
  CHECK(diag.n_warnings() == 0);
  REQUIRE(d.stations.size() == 21);
  CHECK(d.stations.front().x == 0.0);
  CHECK(d.stations.back().x == 100.0);
  check_same_hydrostatics(ch02::build_ship(d, diag).hydrostatics, native_barge());
}

TEST_CASE("hull import: PDStrip records as Fortran reads them (D exponents, the rest of a record's line skipped)") {
  // "1 T 5.0D0 extra": PDStrip's READ of nse, sym, tg skips "extra" (a warning says so); x, nof,
  // ngap on one record; 5.0D0 is Fortran's double-precision 5.0
  Diagnostics diag;
  const auto st = deck::import_hull("f.pd", "1 T 5.0D0 extra\n0.0 3 0\n0 1.0d1 10\n0 0 5.0D0\n",
                                    deck::HullFormat::pdstrip, {}, diag);
  REQUIRE(diag.n_errors() == 0);
  REQUIRE(diag.n_warnings() == 1);
  CHECK(diag.all()[0].where.line == 1);
  CHECK(diag.all()[0].where.column == 11);
  REQUIRE(st.size() == 1);
  REQUIRE(st[0].points.size() == 3);
  CHECK(st[0].points[1].y == 10.0);
  CHECK(st[0].points[2].z == 5.0);
}

TEST_CASE("hull import: the invented pairs layout and bad PDStrip files are refused with located errors") {
  {
    // the layout the old reader took ("n_sections sym", then "x n" and pairs): the first record
    // "nse sym tg" reads the next line's x = 0 as tg, which PDStrip refuses too
    Diagnostics diag;
    deck::import_hull("old.pd", "2 T\n0 3\n0 0  10 0  10 5\n100 3\n0 0  10 0  10 5\n", deck::HullFormat::pdstrip, {},
                      diag);
    REQUIRE(diag.n_errors() == 1);
    CHECK(diag.all()[0].where.line == 2);
    CHECK(diag.all()[0].where.column == 1);
    CHECK(diag.all()[0].message.find("the reference draught tg must be > 0 m") != std::string::npos);
  }
  {
    Diagnostics diag;  // a z list cut short
    deck::import_hull("short.pd", "2 T 5\n0 3 0\n0 10 10\n0 0 5\n10 3 0\n0 10 10\n0 0\n", deck::HullFormat::pdstrip, {},
                      diag);
    REQUIRE(diag.n_errors() == 1);
    CHECK(diag.all()[0].where.line == 7);
    CHECK(diag.all()[0].message.find("ends where z(3) of section 2 of 2") != std::string::npos);
  }
  {
    Diagnostics diag;
    deck::import_hull("bad.pd", "2 maybe 5\n", deck::HullFormat::pdstrip, {}, diag);
    REQUIRE(diag.n_errors() == 1);
    CHECK(diag.all()[0].where.line == 1);
    CHECK(diag.all()[0].where.column == 3);
    CHECK(diag.all()[0].message.find("Fortran logical") != std::string::npos);
  }
  {
    Diagnostics diag;  // sym = T needs y(1) = 0; gaps are refused
    deck::import_hull("y1.pd", "1 T 5\n0 3 0\n1 10 10\n0 0 5\n", deck::HullFormat::pdstrip, {}, diag);
    REQUIRE(diag.n_errors() == 1);
    CHECK(diag.all()[0].message.find("y(1) = 0") != std::string::npos);
    Diagnostics diag2;
    deck::import_hull("gap.pd", "1 T 5\n0 4 1 2\n0 1 2 3\n0 0 1 1\n", deck::HullFormat::pdstrip, {}, diag2);
    REQUIRE(diag2.n_errors() == 1);
    CHECK(diag2.all()[0].where.line == 2);
    CHECK(diag2.all()[0].message.find("ngap = 1") != std::string::npos);
  }
  {
    Diagnostics diag;  // Z_DOWN contradicts PDStrip's axes
    deck::read_deck_from_text("t.dat", barge_head() + "HULL_FILE PDSTRIP a.pd Z_DOWN\n", diag);
    REQUIRE(diag.n_errors() >= 1);
    CHECK(diag.all()[0].message.find("Z_DOWN does not apply to PDSTRIP") != std::string::npos);
  }
}

TEST_CASE("hull import: bad hull files give errors at the hull file's line and column") {
  {
    Diagnostics diag;
    const auto st = deck::import_hull("bad.xyz", "# x y z\n0 0 0\n0 10 5.0x\n0 10 8 9\n", deck::HullFormat::xyz, {},
                                      diag);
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
