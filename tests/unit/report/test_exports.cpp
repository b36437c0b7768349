// Tests of the WAMIT export (round trip through a small reader of the .1/.3/.4/.hst files), the RAO
// export table, and the plot writer (data and scripts; PNG files when gnuplot is on PATH).
#include <doctest/doctest.h>

#include <cmath>
#include <complex>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <tuple>
#include <unistd.h>

#include "core/constants.hpp"
#include "core/error.hpp"
#include "deck/parse.hpp"
#include "pipeline.hpp"
#include "report/export_wamit.hpp"
#include "report/plots.hpp"
#include "report/report.hpp"

using namespace seastrip;
namespace fs = std::filesystem;

namespace {

std::string barge_text(const char* speeds, const char* extra) {
  std::string s =
      "LPP 100\nBREADTH 20\nDRAUGHT 5\nDEPTH 8\nKG 6\nGYRADII 7 25 25\nHEADINGS 180 135 90\n"
      "OMEGA 0.3 0.5 0.7 0.9 1.2\nOUTPUT loads\n";
  s += speeds;
  s += extra;
  for (int i = 0; i <= 10; ++i) s += "STATION " + std::to_string(10 * i) + " 0 0 10 0 10 5 10 8\n";
  return s;
}

Results run(const std::string& text, deck::Deck& d) {
  Diagnostics diag;
  d = deck::read_deck_from_text("barge.dat", text, diag);
  REQUIRE(diag.n_errors() == 0);
  return run_case(d, diag);
}

const std::string& content(const std::vector<report::OutputFile>& files, const std::string& name) {
  for (const auto& f : files)
    if (f.name == name) return f.content;
  FAIL("missing output file " << name);
  static const std::string none;
  return none;
}

// ---- a small WAMIT reader -------------------------------------------------------------------

using Key1 = std::tuple<long, int, int>;  // period [ms], i, j
using Key3 = std::tuple<long, long, int>; // period [ms], beta [milli-deg], i
long key(double v) { return std::lround(v * 1e3); }  // 7 significant digits are written

std::map<Key1, std::pair<double, double>> read_1(const std::string& text) {
  std::map<Key1, std::pair<double, double>> out;
  std::istringstream in(text);
  double per = 0, a = 0, b = 0;
  int i = 0, j = 0;
  while (in >> per >> i >> j >> a >> b) out[{key(per), i, j}] = {a, b};
  return out;
}

std::map<Key1, std::pair<double, double>> read_hst(const std::string& text) {
  std::map<Key1, std::pair<double, double>> out;
  std::istringstream in(text);
  double c = 0;
  int i = 0, j = 0;
  while (in >> i >> j >> c) out[{0, i, j}] = {c, 0.0};
  return out;
}

struct Row3 {
  double mod, pha, re, im;
};
std::map<Key3, Row3> read_3(const std::string& text) {
  std::map<Key3, Row3> out;
  std::istringstream in(text);
  double per = 0, beta = 0;
  int i = 0;
  Row3 r{};
  while (in >> per >> beta >> i >> r.mod >> r.pha >> r.re >> r.im) out[{key(per), std::lround(beta * 1e3), i}] = r;
  return out;
}

int k_of(int i, int j) { return (i > 3 ? 1 : 0) + (j > 3 ? 1 : 0); }

}  // namespace

TEST_CASE("export: WAMIT .1 .3 .4 .hst read back give seastrip's dimensional values (ULEN = L)") {
  deck::Deck d;
  const Results r = run(barge_text("SPEEDS MS 0 2\n", ""), d);
  CHECK(report::wamit_export_problem(d).empty());
  report::WamitOptions opt;
  opt.ulen = 100.0;  // not 1, so that the scaling is tested
  const auto files = report::render_wamit(r, "barge", opt);
  const double rho = r.ship.rho, g = r.ship.g, L = opt.ulen;
  const auto f1 = read_1(content(files, "barge.1"));
  const auto f3 = read_3(content(files, "barge.3"));
  const auto f4 = read_3(content(files, "barge.4"));
  const auto fh = read_hst(content(files, "barge.hst"));
  CHECK(f1.size() == 36 * r.rao.n_frequencies());
  CHECK(f3.size() == 6 * r.rao.n_frequencies() * r.rao.n_headings());
  CHECK(f4.size() == f3.size());
  REQUIRE(r.rao.speeds_ms[0] == 0.0);

  // .1: A_ij = Abar rho L^k, B_ij = Bbar rho omega L^k, k = 3, 4, 5; 7 significant digits written
  for (std::size_t w = 0; w < r.rao.n_frequencies(); ++w) {
    const double om = r.rao.omegas[w];
    const auto& c = r.coefficients.at(0, 0, w);
    for (int i = 1; i <= 6; ++i)
      for (int j = 1; j <= 6; ++j) {
        const auto it = f1.find(Key1{key(2.0 * pi / om), i, j});
        REQUIRE(it != f1.end());
        const double Lk = std::pow(L, 3 + k_of(i, j));
        const double a = c.A(i - 1, j - 1), b = c.B(i - 1, j - 1);
        const double a_scale = std::abs(c.A(i - 1, i - 1)) + std::abs(c.A(j - 1, j - 1)) + 1.0;
        const double b_scale = std::abs(c.B(i - 1, i - 1)) + std::abs(c.B(j - 1, j - 1)) + 1.0;
        CHECK(std::abs(it->second.first * rho * Lk - a) <= 1e-6 * a_scale);
        CHECK(std::abs(it->second.second * rho * om * Lk - b) <= 1e-6 * b_scale);
      }
  }
  // .3 and .4: X = Xbar rho g A L^m, xi = xibar A / L^n; X = Mod e^{i Pha} = Re + i Im (phase lead)
  for (std::size_t w = 0; w < r.rao.n_frequencies(); ++w)
    for (std::size_t h = 0; h < r.rao.n_headings(); ++h) {
      const double per = 2.0 * pi / r.rao.omegas[w];
      const long beta = std::lround(rad_to_deg(r.rao.headings_rad[h]) * 1e3);
      const auto& F = r.wave_loads.at(0, h, w);
      const auto& X = r.rao.at(0, h, w);
      const double f_norm = F.cwiseAbs().maxCoeff(), x_norm = X.head<3>().cwiseAbs().maxCoeff() + 1e-3;
      for (int i = 1; i <= 6; ++i) {
        const auto it3 = f3.find(Key3{key(per), beta, i});
        const auto it4 = f4.find(Key3{key(per), beta, i});
        REQUIRE(it3 != f3.end());
        REQUIRE(it4 != f4.end());
        const double fs = rho * g * std::pow(L, i > 3 ? 3 : 2);
        const std::complex<double> f_back = fs * std::polar(it3->second.mod, deg_to_rad(it3->second.pha));
        const std::complex<double> f_reim = fs * std::complex<double>(it3->second.re, it3->second.im);
        CHECK(std::abs(f_back - F(i - 1)) <= 1e-5 * f_norm);
        CHECK(std::abs(f_reim - F(i - 1)) <= 1e-5 * f_norm);
        const double xs = i > 3 ? 1.0 / L : 1.0;
        const std::complex<double> x_back = xs * std::polar(it4->second.mod, deg_to_rad(it4->second.pha));
        CHECK(std::abs(x_back - X(i - 1)) <= 1e-5 * x_norm);
      }
    }
  // .hst: C_ij = Cbar rho g L^k, k = 2, 3, 4
  const auto& C = r.coefficients.values[0].front().C;
  for (int i = 1; i <= 6; ++i)
    for (int j = 1; j <= 6; ++j) {
      const auto it = fh.find(Key1{0, i, j});
      REQUIRE(it != fh.end());
      const double c = it->second.first * rho * g * std::pow(L, 2 + k_of(i, j));
      CHECK(std::abs(c - C(i - 1, j - 1)) <= 1e-6 * (std::abs(C(2, 2)) + std::abs(C(i - 1, j - 1))));
    }
  // physically: heave restoring rho g A_w, heave RAO -> 1 in long waves with phase 0 (lead convention)
  CHECK(fh.at(Key1{0, 3, 3}).first * rho * g * L * L == doctest::Approx(rho * g * 100.0 * 20.0).epsilon(1e-9));
  const auto long_wave = f4.at(Key3{key(2.0 * pi / 0.3), 180000, 3});
  CHECK(long_wave.mod == doctest::Approx(1.0).epsilon(0.05));
  CHECK(std::abs(long_wave.pha) < 5.0);

  // the RAO table: amplitude and phase agree with re and im, rotations in deg/m
  const std::string csv = report::rao_export_csv(r);
  CHECK(csv.find("# heading_deg: angle from the ship's +x axis") != std::string::npos);
  CHECK(csv.find("\nspeed_ms,heading_deg,omega_rad_s,omega_e_rad_s,period_s,dof,amplitude,amplitude_unit,"
                 "phase_lead_deg,re,im\n") != std::string::npos);
  const std::string pitch_row = "0,180,0.3,0.3,";
  const auto p = csv.find(pitch_row + std::to_string(2.0 * pi / 0.3).substr(0, 6));
  CHECK(p != std::string::npos);
  const auto pitch = csv.find(",pitch,", p);
  REQUIRE(pitch != std::string::npos);
  std::istringstream row(csv.substr(pitch + 7, csv.find('\n', pitch) - pitch - 7));
  std::string amp, unit, pha, re, im;
  std::getline(row, amp, ',');
  std::getline(row, unit, ',');
  std::getline(row, pha, ',');
  std::getline(row, re, ',');
  std::getline(row, im, ',');
  CHECK(unit == "deg/m");
  CHECK(std::stod(amp) == doctest::Approx(rad_to_deg(std::abs(r.rao.at(0, 0, 0)(4)))).epsilon(1e-8));
  CHECK(std::hypot(std::stod(re), std::stod(im)) == doctest::Approx(std::stod(amp)).epsilon(1e-8));
  CHECK(std::stod(pha) == doctest::Approx(rad_to_deg(std::atan2(std::stod(im), std::stod(re)))).epsilon(1e-6));
}

TEST_CASE("export: a deck without zero speed is refused with a clear message") {
  deck::Deck d;
  const Results r = run(barge_text("SPEEDS MS 2 4\n", ""), d);
  const std::string problem = report::wamit_export_problem(d);
  CHECK(problem.find("needs the zero-speed results") != std::string::npos);
  CHECK_THROWS_AS(report::render_wamit(r, "barge"), UsageError);
}

TEST_CASE("plots: data and gnuplot scripts of every figure; PNG and SVG files when gnuplot is on PATH") {
  deck::Deck d;
  const Results r = run(barge_text("SPEEDS MS 0\n", "SPECTRUM north_sea JONSWAP 3 9\n"), d);
  report::ReportOptions opt;
  opt.deck_name = "barge";
  const auto files = report::render_plots(r, opt);
  for (const char* stem : {"rao_v1_heave", "rao_v1_pitch", "coefficients_2d_station6", "wave_spectra",
                           "response_spectra_sea1_v1_h1", "loads_v1", "added_resistance_v1"}) {
    INFO(stem);
    CHECK(!content(files, std::string(stem) + ".dat").empty());
    CHECK(content(files, std::string(stem) + ".gp").find(std::string(stem) + ".'.ext") != std::string::npos);
  }
  CHECK(content(files, "rao_v1_heave.dat").find("# omega[rad/s] lambda/L[-] amp(180) phase(180)") !=
        std::string::npos);
  const fs::path dir = fs::temp_directory_path() / ("seastrip_plots_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  report::prepare_output_dir(dir);
  report::write_atomically(dir, files);
  CHECK(fs::exists(dir / "rao_v1_heave.gp"));
  CHECK(fs::exists(dir / "rao_v1_heave.dat"));
  if (!report::gnuplot_available()) {
    MESSAGE("gnuplot is not on PATH: the PNG/SVG check is skipped");
    return;
  }
  const auto g = report::run_gnuplot(dir, files);
  CHECK(g.failed == 0);
  CHECK(g.scripts > 7);
  for (const auto& f : files) {
    if (f.name.size() < 3 || f.name.substr(f.name.size() - 3) != ".gp") continue;
    const std::string stem = f.name.substr(0, f.name.size() - 3);
    INFO(stem);
    CHECK(fs::exists(dir / (stem + ".png")));
    CHECK(fs::exists(dir / (stem + ".svg")));
  }
  CHECK(!fs::exists(dir / "gnuplot.log"));
  fs::remove_all(dir);
}
