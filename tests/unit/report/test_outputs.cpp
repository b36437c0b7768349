// Tests of the report writers and of writing the outputs safely.
#include <doctest/doctest.h>

#include <csignal>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <sys/resource.h>

#include "core/error.hpp"
#include "deck/parse.hpp"
#include "pipeline.hpp"
#include "report/report.hpp"
#include "report/table.hpp"

using namespace seastrip;
namespace fs = std::filesystem;

namespace {
std::string read(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}
const char* box_deck =
    "TITLE box\nLPP 10\nBREADTH 2\nDRAUGHT 1\nKG 0.5\nGYRADII 0.7 2.5 2.5\n"
    "STATION 0 0 0 1 0 1 1\nSTATION 5 0 0 1 0 1 1\nSTATION 10 0 0 1 0 1 1\nOMEGA 1 2\n";
}  // namespace

TEST_CASE("report: every part of the report is present and the CSV headers are exact") {
  Diagnostics diag;
  const auto d = deck::read_deck_from_text("box.dat", box_deck, diag);
  REQUIRE(diag.n_errors() == 0);
  const Results r = run_case(d, diag);
  report::ReportOptions opt;
  opt.reproducible = true;
  opt.deck_name = "box";
  const auto files = report::render_outputs(r, d, diag, opt);
  REQUIRE(files.size() >= 4);
  CHECK(files[0].name == "box.out");
  const std::string& out = files[0].content;
  for (const char* part : {"CONVENTIONS", "0. INPUT ECHO", "2. SHIP DEFINITION AND HYDROSTATICS",
                           "3. LEWIS CONFORMAL MAPPING", "END OF REPORT", "mu = 180 deg head seas"})
    CHECK(out.find(part) != std::string::npos);
  CHECK(out.find("Run date") == std::string::npos);  // reproducible banner
  for (const auto& f : files) {
    if (f.name == "sections.csv")
      CHECK(f.content.rfind("station,x,breadth,draught,area,area_coefficient,h0,a1,a3,form\n", 0) == 0);
    if (f.name == "section_coefficients.csv")
      CHECK(f.content.rfind("station,x,omega_e,mode,added_mass,damping,wave_amplitude_ratio\n", 0) == 0);
    CHECK(f.content.find("nan") == std::string::npos);
    CHECK(f.content.find("inf") == std::string::npos);
  }
}

TEST_CASE("report: outputs are written atomically and an unwritable folder is an I/O error") {
  const fs::path dir = fs::temp_directory_path() / "seastrip_atomic_test";
  fs::remove_all(dir);
  report::prepare_output_dir(dir);
  report::write_atomically(dir, {{"a.txt", "first\n"}});
  CHECK(read(dir / "a.txt") == "first\n");
  report::write_atomically(dir, {{"a.txt", "second\n"}});
  CHECK(read(dir / "a.txt") == "second\n");
  int n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  CHECK(n == 1);  // no temporary files left behind
  // A file where the folder should be.
  CHECK_THROWS_AS(report::prepare_output_dir(dir / "a.txt"), IoError);
  fs::remove_all(dir);
}

TEST_CASE("report: a write that fails names the final file and the reason, and changes nothing") {
  // Guards issue 27 item 8: a full disk said "cannot write" naming the hidden temporary file only.
  // The file size limit makes write() fail with EFBIG exactly as ENOSPC would on a full disk.
  const fs::path dir = fs::temp_directory_path() / "seastrip_full_disk_test";
  fs::remove_all(dir);
  report::prepare_output_dir(dir);
  report::write_atomically(dir, {{"a.out", "earlier results\n"}});
  struct rlimit old {};
  REQUIRE(::getrlimit(RLIMIT_FSIZE, &old) == 0);
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);  // EFBIG instead of the signal
  struct rlimit small = old;
  small.rlim_cur = 1000;  // bytes
  REQUIRE(::setrlimit(RLIMIT_FSIZE, &small) == 0);
  std::string message;
  try {
    report::write_atomically(dir, {{"b.csv", "small\n"}, {"a.out", std::string(5000, 'x')}});
  } catch (const IoError& e) {
    message = e.what();
  }
  ::setrlimit(RLIMIT_FSIZE, &old);
  std::signal(SIGXFSZ, old_handler);
  CAPTURE(message);
  CHECK(message.find((dir / "a.out").string() + ": cannot write: " + std::strerror(EFBIG)) == 0);
  CHECK(message.find(".a.out.tmp-") != std::string::npos);  // the temporary copy, named as such
  CHECK(read(dir / "a.out") == "earlier results\n");        // nothing was put in place
  CHECK_FALSE(fs::exists(dir / "b.csv"));
  int n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  CHECK(n == 1);  // no temporary files left behind
  fs::remove_all(dir);
}

TEST_CASE("report: the folders a failed run made are taken away if empty, others kept") {
  // Guards issue 27 item 6: a failed run left an empty output folder behind.
  const fs::path top = fs::temp_directory_path() / "seastrip_made_test";
  fs::remove_all(top);
  fs::create_directories(top);
  const std::vector<fs::path> made = report::prepare_output_dir(top / "a" / "b");
  REQUIRE(made.size() == 2);
  CHECK(made[0] == top / "a");
  CHECK(made[1] == top / "a" / "b");
  report::remove_empty_folders(made);
  CHECK_FALSE(fs::exists(top / "a"));
  CHECK(fs::exists(top));  // was there before
  // a made folder that holds something stays, with its parents
  const std::vector<fs::path> again = report::prepare_output_dir(top / "a" / "b");
  report::write_atomically(top / "a" / "b", {{"x.txt", "x\n"}});
  report::remove_empty_folders(again);
  CHECK(fs::exists(top / "a" / "b" / "x.txt"));
  CHECK(report::prepare_output_dir(top / "a" / "b").empty());  // nothing new made
  fs::remove_all(top);
}

TEST_CASE("report: a non-finite number never reaches a CSV file") {
  CHECK_THROWS(report::csv_number(std::numeric_limits<double>::quiet_NaN()));
  CHECK_THROWS(report::csv_number(std::numeric_limits<double>::infinity()));
  CHECK(report::csv_number(0.0) == "0");
  CHECK(report::csv_number(-0.0) == "0");
}

TEST_CASE("manual: every output excerpt in manual/*.md appears verbatim in its golden file") {
  // An excerpt is a fenced block right after a line "<!-- excerpt: reference_output/<deck>/<file> -->".
  const fs::path root(SEASTRIP_SOURCE_DIR);
  int n_excerpts = 0;
  for (const auto& e : fs::directory_iterator(root / "manual")) {
    if (e.path().extension() != ".md") continue;
    std::istringstream in(read(e.path()));
    std::string line, source;
    while (std::getline(in, line)) {
      const std::string tag = "<!-- excerpt: ";
      if (line.rfind(tag, 0) != 0) continue;
      source = line.substr(tag.size(), line.find(" -->") - tag.size());
      std::getline(in, line);  // opening fence
      std::string block;
      while (std::getline(in, line) && line.rfind("```", 0) != 0) block += line + "\n";
      const std::string golden = read(root / source);
      INFO("excerpt in " << e.path().filename().string() << " from " << source);
      CHECK(!golden.empty());
      CHECK(golden.find(block) != std::string::npos);
      ++n_excerpts;
    }
  }
  CHECK(n_excerpts >= 1);
}

TEST_CASE("report: every report part is present for a full deck, and OUTPUT selects them") {
  const fs::path root(SEASTRIP_SOURCE_DIR);
  Diagnostics diag;
  const auto d = deck::read_deck((root / "decks/series60_seastates/series60_seastates.dat").string(), diag);
  REQUIRE(diag.n_errors() == 0);
  // the deck has no OUTPUT card: add OUTPUT all by reading its text with one more card
  std::string text = read(root / "decks/series60_seastates/series60_seastates.dat");
  text += "OUTPUT all\n";
  Diagnostics d2;
  const auto full = deck::read_deck_from_text((root / "decks/series60_seastates/x.dat").string(), text, d2);
  REQUIRE(d2.n_errors() == 0);
  const Results r = run_case(full, d2);
  report::ReportOptions opt;
  opt.reproducible = true;
  opt.deck_name = "full";
  const std::string out = report::render_outputs(r, full, d2, opt).front().content;
  for (const char* part :
       {" 0. INPUT ECHO", " 2. SHIP DEFINITION AND HYDROSTATICS", " 3. LEWIS CONFORMAL MAPPING",
        " 3. TWO-DIMENSIONAL POTENTIAL COEFFICIENTS", " 4. VISCOUS DAMPING", " 5. HYDROMECHANIC COEFFICIENTS",
        " 6. WAVE EXCITING FORCES", " 7. TRANSFER FUNCTIONS", " 8. SHEAR FORCES, BENDING AND TORSIONAL MOMENTS",
        " 9. ADDED RESISTANCE", " 10. WAVE SPECTRA", " 11. STATISTICS"}) {
    INFO(part);
    CHECK(out.find(part) != std::string::npos);
  }
  // OUTPUT none: hydrostatics only
  std::string text2 = read(root / "decks/series60_seastates/series60_seastates.dat");
  text2 += "OUTPUT none\n";
  Diagnostics d3;
  const auto bare = deck::read_deck_from_text("y.dat", text2, d3);
  REQUIRE(d3.n_errors() == 0);
  const std::string out2 = report::render_outputs(run_case(bare, d3), bare, d3, opt).front().content;
  CHECK(out2.find(" 2. SHIP DEFINITION AND HYDROSTATICS") != std::string::npos);
  CHECK(out2.find(" 7. TRANSFER FUNCTIONS") == std::string::npos);
  CHECK(out2.find(" 0. INPUT ECHO") == std::string::npos);
}

TEST_CASE("report: speeds in the deck's unit beside m/s, rotations' units in every header (issue 18 items 9, 10)") {
  // guards issue 18 item 9: "SPEEDS KNOTS 12" was printed only as "6.1733333 m/s"
  SpeedGrid g;
  g.speeds_ms = {0.0, 12.0 * 1852.0 / 3600.0};
  g.froude = {0.0, 0.2036};
  g.as_given = {0.0, 12.0};
  g.given_unit = "kn";
  CHECK(report::speed_text(g, 1) == "6.173 m/s = 12 kn (Fn = 0.2036)");
  CHECK(report::speed_text(g, 0) == "0.000 m/s = 0 kn (Fn = 0.0000)");
  g.given_unit = "m/s";
  CHECK(report::speed_text(g, 1) == "6.173 m/s (Fn = 0.2036)");

  Diagnostics diag;
  const auto d = deck::read_deck_from_text("box.dat", std::string(box_deck) + "SPEEDS KNOTS 0 12.5\n", diag);
  REQUIRE(diag.n_errors() == 0);
  const Results r = run_case(d, diag);
  report::ReportOptions opt;
  opt.reproducible = true;
  opt.deck_name = "box";
  const auto files = report::render_outputs(r, d, diag, opt);
  const std::string& out = files[0].content;
  CHECK(out.find("SPEED 6.431 m/s = 12.5 kn (Fn = ") != std::string::npos);
  // guards issue 18 item 10: the ch.7 unit row says what a rotation is per (wave slope), rao.csv
  // names the unit of each row and gives deg/m as well
  CHECK(out.find("[rad/rad]") != std::string::npos);
  for (const auto& f : files)
    if (f.name == "rao.csv") {
      CHECK(f.content.rfind("speed_ms,froude,heading_deg,omega,omega_e,wave_length,dof,amplitude,amplitude_unit,"
                            "phase_deg,amplitude_deg,physical\n",
                            0) == 0);
      CHECK(f.content.find(",pitch,") != std::string::npos);
      const auto p = f.content.find(",pitch,");
      const std::string row = f.content.substr(p, f.content.find('\n', p) - p);
      CHECK(row.find(",rad/m,") != std::string::npos);
    }
}

TEST_CASE("report: negligible probabilities print as 0, the period of a zero response as '-' (issue 18 item 9)") {
  // guards issue 18 item 9: "3.9E-298" and "T2 ROLL 0.000 s" were printed
  const report::Table t({{"P", "-", 12, 4, 'P'}, {"T2", "s", 8, 3, 'T'}, {"T2", "s", 8, 3, 'T'}});
  CHECK(t.row({3.9e-298, 0.0, 7.25}) == "  0.0000E+00       -   7.250\n");
  CHECK(t.row({2.5e-12, 0.0, 1.0}) == "  2.5000E-12       -   1.000\n");
  CHECK(report::printed_probability(9.9e-13) == 0.0);
  CHECK(report::printed_probability(1e-12) == 1e-12);
}

TEST_CASE(
    "report: a contents list whose line numbers point at the parts, and a summary of peaks and natural periods (issue 18 item 8)") {
  // guards issue 18 item 8: the report (6,900 lines for an ordinary deck) had no contents and no summary
  Diagnostics diag;
  const auto d = deck::read_deck_from_text("box.dat", std::string(box_deck) + "SPEEDS MS 0 1\nHEADINGS 180 90\n", diag);
  REQUIRE(diag.n_errors() == 0);
  const Results r = run_case(d, diag);
  report::ReportOptions opt;
  opt.reproducible = true;
  opt.deck_name = "box";
  const std::string out = report::render_outputs(r, d, diag, opt)[0].content;
  std::vector<std::string> lines;
  {
    std::istringstream in(out);
    std::string l;
    while (std::getline(in, l)) lines.push_back(l);
  }
  const auto c = out.find(" CONTENTS (line numbers in this file)\n");
  REQUIRE(c != std::string::npos);
  std::istringstream toc(out.substr(c));
  std::string l;
  std::getline(toc, l);
  int n = 0;
  while (std::getline(toc, l) && !l.empty()) {
    std::istringstream row(l);
    std::size_t number = 0;
    row >> number;
    std::string title;
    std::getline(row, title);
    title = title.substr(title.find_first_not_of(' '));
    REQUIRE(number >= 1);
    REQUIRE(number <= lines.size());
    INFO(l);
    CHECK(lines[number - 1].find(title) != std::string::npos);
    ++n;
  }
  CHECK(n >= 10);  // summary, echo, parts 2-9, warnings
  // the summary: natural periods bounded by the dry (a33 = 0) and the heaviest (largest a33 of the
  // run) values, T = 2 pi sqrt((m + a33)/c33), at each speed
  const auto s = out.find("SUMMARY OF THE TRANSFER FUNCTIONS");
  REQUIRE(s != std::string::npos);
  const auto p = out.find("natural periods: heave ", s);
  REQUIRE(p != std::string::npos);
  const double t_heave = std::stod(out.substr(p + 23));
  const double m = r.coefficients.mass(2, 2), c33 = r.coefficients.values[0].front().C(2, 2);
  double a_max = 0.0;
  for (const auto& e : r.coefficients.values[0]) a_max = std::max(a_max, e.A(2, 2));
  CHECK(t_heave > 2.0 * 3.141592653589793 * std::sqrt(m / c33));
  CHECK(t_heave < 2.0 * 3.141592653589793 * std::sqrt((m + a_max) / c33));
  // roll in head seas is zero at every frequency: no row; heave at 180 deg has one
  const std::string block = out.substr(s, out.find("SPEED 1.000", s) - s);
  CHECK(block.find("    180.0   heave") != std::string::npos);
  CHECK(block.find("    180.0    roll") == std::string::npos);
  CHECK(block.find("     90.0    roll") != std::string::npos);
}
