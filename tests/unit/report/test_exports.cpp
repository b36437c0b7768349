// Tests of the WAMIT export (round trip through a small reader of the .1/.3/.4/.hst files), the RAO
// export table, and the plot writer (data and scripts; PNG files when gnuplot is on PATH).
#include <doctest/doctest.h>

#include <chrono>
#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>
#include <unistd.h>

#include <fmt/format.h>

#include "core/constants.hpp"
#include "core/dof.hpp"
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

std::string fmt_name(int i) { return "s" + std::to_string(i) + ".gp"; }

const std::string& content(const std::vector<report::OutputFile>& files, const std::string& name) {
  for (const auto& f : files)
    if (f.name == name) return f.content;
  FAIL("missing output file " << name);
  static const std::string none;
  return none;
}

// ---- a small WAMIT reader -------------------------------------------------------------------

using Key1 = std::tuple<long, int, int>;             // period [ms], i, j
using Key3 = std::tuple<long, long, int>;            // period [ms], beta [milli-deg], i
long key(double v) { return std::lround(v * 1e3); }  // 7 significant digits are written

std::map<Key1, std::pair<double, double>> read_1(const std::string& text) {
  std::map<Key1, std::pair<double, double>> out;
  std::istringstream in(text);
  std::string line;
  // PER I J Abar Bbar; PER <= 0 (0: infinite frequency, -1: zero frequency) has no Bbar
  while (std::getline(in, line)) {
    std::istringstream row(line);
    double per = 0, a = 0, b = 0;
    int i = 0, j = 0;
    if (!(row >> per >> i >> j >> a)) continue;
    if (per > 0) {
      REQUIRE(static_cast<bool>(row >> b));
    } else {
      CHECK(!static_cast<bool>(row >> b));
    }
    out[{key(per), i, j}] = {a, b};
  }
  return out;
}

// A reader of the constants, written from the formats' definitions (WAMIT user manual, ch.4 input
// files, and its .mmx output): .frc alternative form 2, .pot, .mmx.
struct Frc {
  double rho = 0, xcg = 1, ycg = 1, zcg = 1;
  int imass = -1, idamp = -1, istif = -1, nbetah = -1, nfield = -1;
  double mass[6][6]{};
};
Frc read_frc(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);  // header
  std::getline(in, line);  // IOPTN(1..9)
  std::istringstream opt(line);
  int n_opt = 0, v = 0;
  while (opt >> v) ++n_opt;
  CHECK(n_opt == 9);
  Frc f;
  auto next = [&]() {
    std::getline(in, line);
    return std::istringstream(line);
  };
  next() >> f.rho;
  next() >> f.xcg >> f.ycg >> f.zcg;
  next() >> f.imass;
  if (f.imass == 1)
    for (auto& row : f.mass) {
      auto r = next();
      for (double& m : row) r >> m;
    }
  next() >> f.idamp;
  next() >> f.istif;
  next() >> f.nbetah;
  next() >> f.nfield;
  return f;
}
struct Pot {
  double hbot = 0;
  std::vector<double> periods, headings;
};
Pot read_pot(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);  // header
  Pot p;
  in >> p.hbot;
  std::getline(in, line);
  std::getline(in, line);  // IRAD IDIFF
  int n = 0;
  in >> n;
  std::getline(in, line);
  for (int i = 0; i < n; ++i) {
    double t = 0;
    in >> t;
    p.periods.push_back(t);
  }
  in >> n;
  std::getline(in, line);
  for (int i = 0; i < n; ++i) {
    double b = 0;
    in >> b;
    p.headings.push_back(b);
  }
  return p;
}
/// .mmx: the "Gravity:  g  Length scale:  ULEN" line and the "I J M" rows.
std::pair<std::pair<double, double>, std::map<std::pair<int, int>, double>> read_mmx(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  std::pair<double, double> g_len{0, 0};
  std::map<std::pair<int, int>, double> m;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::string w0, w1, w2;
    row >> w0;
    if (w0 == "Gravity:") {
      row >> g_len.first >> w1 >> w2 >> g_len.second;
      CHECK(w1 + " " + w2 == "Length scale:");
      continue;
    }
    std::istringstream nums(line);
    int i = 0, j = 0;
    double v = 0;
    if (nums >> i >> j >> v) m[{i, j}] = v;
  }
  return {g_len, m};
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
  CHECK(f1.size() == 36 * r.rao.axes->n_frequencies() + 9);  // + PER = 0: surge, heave, pitch (issue 18 item 13)
  CHECK(f3.size() == 6 * r.rao.axes->n_frequencies() * r.rao.axes->n_headings());
  CHECK(f4.size() == f3.size());
  REQUIRE(r.rao.axes->speeds_ms[0] == 0.0);

  // .1: A_ij = Abar rho L^k, B_ij = Bbar rho omega L^k, k = 3, 4, 5; 7 significant digits written
  for (std::size_t w = 0; w < r.rao.axes->n_frequencies(); ++w) {
    const double om = r.rao.axes->omegas[w];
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
  for (std::size_t w = 0; w < r.rao.axes->n_frequencies(); ++w)
    for (std::size_t h = 0; h < r.rao.axes->n_headings(); ++h) {
      const double per = 2.0 * pi / r.rao.axes->omegas[w];
      const long beta = std::lround(rad_to_deg(r.rao.axes->headings_rad[h]) * 1e3);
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
  // one rule for round-off in every file (guards issue 18 item 13: A26 = 1e-17 was written in .1 and
  // .hst but zeroed in .3/.4): no written value is a nonzero at round-off level, |v| <= 1e-10 of
  // sqrt(|v_ii v_jj|) for matrices (of the same-kind diagonal where that is 0)
  auto check_matrix = [](auto get) {
    double dmax[2] = {0, 0};
    for (int i = 1; i <= 6; ++i) dmax[i > 3] = std::max(dmax[i > 3], std::abs(get(i, i)));
    for (int i = 1; i <= 6; ++i)
      for (int j = 1; j <= 6; ++j) {
        const double di = std::abs(get(i, i)) > 0 ? std::abs(get(i, i)) : dmax[i > 3];
        const double dj = std::abs(get(j, j)) > 0 ? std::abs(get(j, j)) : dmax[j > 3];
        const double v = std::abs(get(i, j));
        INFO("entry " << i << j << " = " << v);
        CHECK((v == 0.0 || v > 1e-10 * std::sqrt(di * dj)));
      }
  };
  for (std::size_t w = 0; w < r.rao.axes->n_frequencies(); ++w) {
    const long p = key(2.0 * pi / r.rao.axes->omegas[w]);
    check_matrix([&](int i, int j) { return f1.at(Key1{p, i, j}).first; });
    check_matrix([&](int i, int j) { return f1.at(Key1{p, i, j}).second; });
  }
  check_matrix([&](int i, int j) { return fh.at(Key1{0, i, j}).first; });
  // physically: heave restoring rho g A_w, heave RAO -> 1 in long waves with phase 0 (lead convention)
  CHECK(fh.at(Key1{0, 3, 3}).first * rho * g * L * L == doctest::Approx(rho * g * 100.0 * 20.0).epsilon(1e-9));
  const auto long_wave = f4.at(Key3{key(2.0 * pi / 0.3), 180000, 3});
  CHECK(long_wave.mod == doctest::Approx(1.0).epsilon(0.05));
  CHECK(std::abs(long_wave.pha) < 5.0);

  // the RAO table: amplitude and phase agree with re and im, rotations in rad/m as rao.csv and .4, and
  // in deg/m in amplitude_deg (guards issue 18 item 10: rao.csv had rad/m, this table deg/m)
  const std::string csv = report::rao_export_csv(r);
  CHECK(csv.find("# heading_deg: angle from the ship's +x axis") != std::string::npos);
  CHECK(csv.find("\nspeed_ms,heading_deg,omega_rad_s,omega_e_rad_s,period_s,dof,amplitude,amplitude_unit,"
                 "phase_lead_deg,re,im,amplitude_deg\n") != std::string::npos);
  const std::string pitch_row = "0,180,0.3,0.3,";
  const auto p = csv.find(pitch_row + std::to_string(2.0 * pi / 0.3).substr(0, 6));
  CHECK(p != std::string::npos);
  const auto pitch = csv.find(",pitch,", p);
  REQUIRE(pitch != std::string::npos);
  std::istringstream row(csv.substr(pitch + 7, csv.find('\n', pitch) - pitch - 7));
  std::string amp, unit, pha, re, im, amp_deg;
  std::getline(row, amp, ',');
  std::getline(row, unit, ',');
  std::getline(row, pha, ',');
  std::getline(row, re, ',');
  std::getline(row, im, ',');
  std::getline(row, amp_deg, ',');
  CHECK(unit == "rad/m");
  CHECK(std::stod(amp) == doctest::Approx(std::abs(r.rao.at(0, 0, 0)(4))).epsilon(1e-8));
  CHECK(std::stod(amp_deg) == doctest::Approx(rad_to_deg(std::stod(amp))).epsilon(1e-8));
  CHECK(std::hypot(std::stod(re), std::stod(im)) == doctest::Approx(std::stod(amp)).epsilon(1e-8));
  CHECK(std::stod(pha) == doctest::Approx(rad_to_deg(std::atan2(std::stod(im), std::stod(re)))).epsilon(1e-6));
}

TEST_CASE("export: rho, g, ULEN, depth, mass and G travel with the WAMIT files, PER = 0 is the infinite-frequency limit") {
  // guards issue 18 item 13: nothing carried rho, g, ULEN, the depth or the mass matrix, so a reader
  // re-dimensionalised a fresh-water deck with 1025 kg/m^3; and there was no omega -> infinity line
  deck::Deck d;
  const Results r = run(barge_text("SPEEDS MS 0\n", "DENSITY 1000\nGRAVITY 9.80665\nWATER_DEPTH 40\n"), d);
  report::WamitOptions opt;
  opt.ulen = 10.0;
  const auto files = report::render_wamit(r, "barge", opt);
  const Frc frc = read_frc(content(files, "barge.frc"));
  CHECK(frc.rho == 1000.0);
  CHECK(frc.xcg == 0.0);  // the body origin is G
  CHECK(frc.ycg == 0.0);
  CHECK(frc.zcg == 0.0);
  CHECK(frc.imass == 1);
  CHECK(frc.idamp == 0);
  CHECK(frc.istif == 0);
  CHECK(frc.nbetah == 0);
  CHECK(frc.nfield == 0);
  // the mass matrix about G: m = rho nabla (no MASS card) on the diagonal, I = m k^2 (GYRADII 7 25 25)
  const double m = 1000.0 * 100.0 * 20.0 * 5.0;
  CHECK(frc.mass[0][0] == doctest::Approx(m).epsilon(1e-6));
  CHECK(frc.mass[2][2] == doctest::Approx(m).epsilon(1e-6));
  CHECK(frc.mass[3][3] == doctest::Approx(m * 7.0 * 7.0).epsilon(1e-6));
  CHECK(frc.mass[4][4] == doctest::Approx(m * 25.0 * 25.0).epsilon(1e-6));
  CHECK(frc.mass[0][4] == 0.0);
  const Pot pot = read_pot(content(files, "barge.pot"));
  CHECK(pot.hbot == 40.0);
  REQUIRE(pot.periods.size() == 5);
  CHECK(pot.periods[0] == doctest::Approx(2.0 * pi / 0.3).epsilon(1e-6));
  CHECK(pot.headings == std::vector<double>{180.0, 135.0, 90.0});
  const auto [g_len, mmx] = read_mmx(content(files, "barge.mmx"));
  CHECK(g_len.first == 9.80665);
  CHECK(g_len.second == 10.0);
  CHECK(mmx.size() == 36);
  CHECK(mmx.at({3, 3}) == doctest::Approx(m).epsilon(1e-6));
  CHECK(mmx.at({5, 5}) == doctest::Approx(m * 625.0).epsilon(1e-6));

  // PER = 0 (WAMIT: zero period = infinite frequency): surge, heave and pitch only; no PER = -1 (the
  // zero-frequency limit of 2-D heave does not exist)
  const auto f1 = read_1(content(files, "barge.1"));
  int n_inf = 0, n_zero = 0;
  for (const auto& [k, v] : f1) {
    n_inf += std::get<0>(k) == 0;
    n_zero += std::get<0>(k) < 0;
  }
  CHECK(n_inf == 9);
  CHECK(n_zero == 0);
  // the heave limit from its definition: every station of the barge is the same box B = 20 m,
  // T = 5 m, M33'(inf) = (rho pi B^2/8) [(1 + a1)^2 + 3 a3^2]/(1 + a1 + a3)^2 (Lewis 1929) with the
  // Lewis coefficients of ch.3; A33 = L M33', A55 = M33' L^3/12 about midships (G is there: LCG =
  // LCB of the box), A35 = 0 by fore-and-aft symmetry (written as 0: the round-off rule).
  REQUIRE(r.lewis.size() == 11);
  const double a1 = r.lewis[5].a1, a3 = r.lewis[5].a3;
  const double m33 = 1000.0 * pi * 400.0 / 8.0 * ((1 + a1) * (1 + a1) + 3 * a3 * a3) / ((1 + a1 + a3) * (1 + a1 + a3));
  const double L = opt.ulen;
  CHECK(f1.at(Key1{0, 3, 3}).first * 1000.0 * std::pow(L, 3) == doctest::Approx(100.0 * m33).epsilon(1e-5));
  // Simpson over 11 equally spaced stations is exact for x^2; 1e-5 covers the 7 digits written
  CHECK(f1.at(Key1{0, 5, 5}).first * 1000.0 * std::pow(L, 5) == doctest::Approx(m33 * 1e6 / 12.0).epsilon(1e-5));
  CHECK(f1.at(Key1{0, 3, 5}).first == 0.0);
  CHECK(f1.at(Key1{0, 5, 3}).first == 0.0);
  // surge: the frequency-independent Sargent-Kaplan added mass, the same as at every frequency
  CHECK(f1.at(Key1{0, 1, 1}).first == f1.at(Key1{key(2.0 * pi / 0.3), 1, 1}).first);
}

TEST_CASE("export: a deck without zero speed is refused with a clear message") {
  deck::Deck d;
  const Results r = run(barge_text("SPEEDS MS 2 4\n", ""), d);
  const std::string problem = report::wamit_export_problem(d);
  CHECK(problem.find("needs the zero-speed results") != std::string::npos);
  CHECK_THROWS_AS(report::render_wamit(r, "barge"), UsageError);
}

TEST_CASE("plots: data and gnuplot scripts of every figure, PNG and SVG files when gnuplot is on PATH") {
  deck::Deck d;
  const Results r = run(barge_text("SPEEDS MS 0\n", "SPECTRUM north_sea JONSWAP 3 9\n"), d);
  report::ReportOptions opt;
  opt.deck_name = "barge";
  const auto files = report::render_plots(r, opt);
  // names say what a figure shows: the speed in the deck's unit, the sea state's name, the heading
  // (guards issue 18 item 12: rao_v1_heave, response_spectra_sea1_v1_h1 named indices)
  for (const char* stem : {"rao_heave_V0ms", "rao_pitch_V0ms", "coefficients_2d_station6_x50m", "wave_spectra",
                           "response_spectra_north_sea_V0ms_mu180", "loads_V0ms", "added_resistance_V0ms"}) {
    INFO(stem);
    CHECK(!content(files, std::string(stem) + ".dat").empty());
    CHECK(content(files, std::string(stem) + ".gp").find(std::string(stem) + ".'.ext") != std::string::npos);
  }
  CHECK(content(files, "rao_heave_V0ms.dat").find("# omega[rad/s] lambda/L[-] amp(180) phase(180)") !=
        std::string::npos);
  // at zero speed omega_e = omega: no encounter-frequency panel
  CHECK(content(files, "rao_heave_V0ms.gp").find("omega_e") == std::string::npos);
  const fs::path dir = fs::temp_directory_path() / ("seastrip_plots_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  report::prepare_output_dir(dir);
  report::write_atomically(dir, files);
  CHECK(fs::exists(dir / "rao_heave_V0ms.gp"));
  CHECK(fs::exists(dir / "rao_heave_V0ms.dat"));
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

TEST_CASE(
    "plots: zero responses not drawn, colour-blind-safe colours, readable added resistance, speed in knots (issue 18 item 12)") {
  // guards issue 18 item 12: roll in head seas was drawn as a flat zero line with its phases; the
  // following-sea added resistance ch.9 flags as unreliable set the y range; default colours
  std::string text = barge_text("SPEEDS KNOTS 0 5\n", "");
  text.replace(text.find("HEADINGS 180 135 90"), 19, "HEADINGS 180 90 45");
  deck::Deck d;
  const Results r = run(text, d);
  report::ReportOptions opt;
  opt.deck_name = "barge";
  const auto files = report::render_plots(r, opt);
  const std::string& roll = content(files, "rao_roll_V5kn.gp");
  CHECK(roll.find("title 'mu = 180 deg'") == std::string::npos);  // zero by symmetry: not drawn
  CHECK(roll.find("title 'mu = 90 deg'") != std::string::npos);
  CHECK(roll.find("linecolor rgb '#0072B2'") != std::string::npos);  // Okabe-Ito blue first
  CHECK(roll.find("V = 2.572 m/s = 5 kn (Fn = 0.082)") != std::string::npos);
  const std::string& heave = content(files, "rao_heave_V5kn.gp");
  // the amplitudes also against lambda/L (column 2 of the data, logarithmic axis)
  CHECK(heave.find("set xlabel 'lambda / L [-]'\n  set ylabel 'heave amplitude [m/m]'\n  set logscale x\n") !=
        std::string::npos);
  CHECK(heave.find("'rao_heave_V5kn.dat' using 2:3 ") != std::string::npos);
  CHECK(heave.find("title 'mu = 180 deg'") != std::string::npos);
  for (const auto& f : files) {
    if (f.name.size() < 3 || f.name.substr(f.name.size() - 3) != ".gp") continue;
    std::istringstream in(f.content);
    std::string line;
    while (std::getline(in, line))
      if (line.find(".dat' using ") != std::string::npos) {
        INFO(f.name << ": " << line);
        CHECK(line.find("linecolor rgb '#") != std::string::npos);
      }
  }
  // 2-D coefficients: roll in panels of its own (it drew flat at zero beside sway and heave), and the
  // panels of every figure share one plot area so that they line up
  for (const auto& f : files)
    if (f.name.rfind("coefficients_2d_station", 0) == 0 && f.name.find(".gp") != std::string::npos) {
      CHECK(f.content.find("set ylabel 'roll added mass [-]'") != std::string::npos);
      CHECK(f.content.find("set multiplot layout 4,1") != std::string::npos);
    }
  CHECK(roll.find("set lmargin at screen 0.10") != std::string::npos);
  CHECK(roll.find("set rmargin at screen 0.62") != std::string::npos);
  const std::string& ar = content(files, "added_resistance_V5kn.gp");
  CHECK(ar.find("set xrange [*:3]") != std::string::npos);
  // the 45 deg (following-sea) radiated-energy column is NaN on every row; 180 deg is not
  const std::string& dat = content(files, "added_resistance_V5kn.dat");
  std::istringstream in(dat);
  std::string line;
  int rows = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream row(line);
    std::vector<std::string> c;
    std::string v;
    while (row >> v) c.push_back(v);
    REQUIRE(c.size() == 8);  // lambda/L, omega, then (radiated, pressure) x 3 headings
    CHECK(c[2] != "NaN");
    CHECK(c[6] == "NaN");
    ++rows;
  }
  CHECK(rows == 5);
}

TEST_CASE("plots: the response spectra drawn are ch.11's, whose trapezoid is the printed m0 (issue 19 item 6)") {
  // guards issue 19 item 6: report/plots.cpp built its own response spectra (and, before issue 17,
  // other ones than ch.11 integrated); now ch.11 returns them (SpectrumRecord::density) and the plot
  // data are those numbers, formatted ("{:.8g}": 1e-7 relative), found by the speed and heading
  // indices of the record (not by comparing doubles). Long-crested sea: the trapezoid of the density on
  // its nodes is m0 of the same statistics entry to rounding (1e-12 relative).
  deck::Deck d;
  const Results r = run(barge_text("SPEEDS MS 0 2\n", "SPECTRUM north_sea JONSWAP 3 9\n"), d);
  report::ReportOptions opt;
  opt.deck_name = "barge";
  const auto files = report::render_plots(r, opt);
  REQUIRE(r.statistics.spectra.size() == 2 * 3);  // 1 sea state x 2 speeds x 3 headings
  for (const auto& rec : r.statistics.spectra) {
    // file names say the sea state, the speed in the deck's unit and the heading (issue 18 item 12)
    const std::string stem = fmt::format("response_spectra_north_sea_V{:g}ms_mu{:g}", rec.speed_ms,
                                         std::round(rad_to_deg(rec.heading_rad)));
    INFO(stem);
    CHECK(rec.speed_ms == r.conditions.speeds.speeds_ms[rec.speed]);
    CHECK(rec.heading_rad == r.conditions.headings.headings_rad[rec.heading]);
    std::istringstream in(content(files, stem + ".dat"));
    std::string line;
    std::size_t k = 0;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#') continue;
      std::istringstream row(line);
      double om = 0.0, s_zeta = 0.0;
      row >> om >> s_zeta;
      REQUIRE(k < rec.density[0].omegas.size());
      CHECK(om == doctest::Approx(rec.density[0].omegas[k]).epsilon(1e-7));
      for (Dof dof : all_dofs) {
        double v = 0.0;
        row >> v;
        const double c = is_rotation(dof) ? rad_to_deg(1.0) * rad_to_deg(1.0) : 1.0;
        CHECK(v == doctest::Approx(c * rec.density[static_cast<std::size_t>(idx(dof))].density[k]).epsilon(1e-7));
      }
      ++k;
    }
    CHECK(k == rec.density[0].omegas.size());
    for (Dof dof : {Dof::heave, Dof::pitch}) {
      const auto& sp = rec.density[static_cast<std::size_t>(idx(dof))];
      double m0 = 0.0;
      for (std::size_t i = 1; i < sp.omegas.size(); ++i)
        m0 += 0.5 * (sp.density[i] + sp.density[i - 1]) * (sp.omegas[i] - sp.omegas[i - 1]);
      const auto& e = r.statistics.at(rec.sea_state, rec.speed, rec.heading, ch11::ResponseKey::of_motion(dof));
      CHECK(m0 == doctest::Approx(e.stats.moments.m0).epsilon(1e-12));
    }
  }
}

TEST_CASE(
    "report: relative_motions.csv prints ch.11's swell-up, the one its green-water statistics use (issue 19 item 6)") {
  // guards issue 19 item 6: the writer worked out the length of entrance and Tasaki's swell-up itself
  // (and the pipeline again for ch.11). A barge whose last station (x = 100 m) is half as broad: the
  // length of entrance L_E = 100 - 90 = 10 m (98 % of the largest breadth, B = 20 m, is reached at
  // x = 90 m). At the point in it the static swell-up is C_static (B/L_E) V^2/g [Tasaki 1963], by hand
  // here; the midship point gets none, and its amplitude is not multiplied by C_dynamic.
  std::string text = barge_text(
      "SPEEDS MS 0 2\n", "SPECTRUM north_sea JONSWAP 3 9\nSWELL_UP 0.375 1.25\nPOINT bow 95 0 7\nPOINT mid 50 0 7\n");
  const std::string last = "STATION 100 0 0 10 0 10 5 10 8\n";
  REQUIRE(text.find(last) != std::string::npos);
  text.replace(text.find(last), last.size(), "STATION 100 0 0 5 0 5 5 5 8\n");
  deck::Deck d;
  const Results r = run(text, d);
  const ch11::PointSwellUp& sw = r.swell_up;
  CHECK(sw.entrance_length == doctest::Approx(10.0));
  REQUIRE(sw.in_entrance.size() == 2);
  CHECK(sw.in_entrance[0]);
  CHECK(!sw.in_entrance[1]);
  const double by_hand = 0.375 * (20.0 / 10.0) * 2.0 * 2.0 / r.ship.g;  // [m] at V = 2 m/s
  CHECK(sw.static_rise[0][1] == doctest::Approx(by_hand).epsilon(1e-12));
  CHECK(sw.static_rise[0][0] == 0.0);  // V = 0
  CHECK(sw.static_rise[1][1] == 0.0);  // outside the entrance
  CHECK(sw.dynamic_factor[0] == 1.25);
  CHECK(sw.dynamic_factor[1] == 1.0);
  // what the csv prints, row by row (point, speed, ..., amplitude, ..., amplitude_swell_up, static_swell_up)
  std::istringstream in(report::relative_motions_csv(r));
  std::string line;
  std::getline(in, line);  // header
  int rows = 0;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) f.push_back(c);
    REQUIRE(f.size() == 10);
    const std::size_t p = f[0] == "bow" ? 0 : 1, s = std::stod(f[1]) > 0.0 ? 1 : 0;
    // csv_number prints 10 significant digits
    CHECK(std::stod(f[9]) == doctest::Approx(sw.static_rise[p][s]).epsilon(1e-9));
    CHECK(std::stod(f[8]) == doctest::Approx(sw.dynamic_factor[p] * std::stod(f[5])).epsilon(1e-9));
    ++rows;
  }
  CHECK(rows == 2 * 2 * 3 * 5);
  // the green-water events at the bow: freeboard 2 m less the same static swell-up
  bool seen = false;
  for (const auto& ev : r.statistics.events)
    if (ev.point == "bow" && ev.speed == 1) {
      CHECK(ev.level == doctest::Approx(2.0 - by_hand).epsilon(1e-12));
      seen = true;
    }
  CHECK(seen);
}

TEST_CASE("plots: RAO against the encounter frequency at speed (issue 18 item 12)") {
  // guards issue 18 item 12: RAOs were drawn against the wave frequency (and lambda/L) only
  deck::Deck d;
  const Results r = run(barge_text("SPEEDS KNOTS 10\n", ""), d);
  report::ReportOptions opt;
  const auto files = report::render_plots(r, opt);
  const std::string& gp = content(files, "rao_heave_V10kn.gp");
  CHECK(gp.find("set multiplot layout 4,1") != std::string::npos);
  // 3 headings: amp/phase columns 3..8, physical 9..11, omega_e 12..14; head seas (180 deg) first
  CHECK(gp.find("set xlabel 'encounter frequency omega_e = omega - k V cos(mu) [rad/s]'") != std::string::npos);
  CHECK(gp.find("'rao_heave_V10kn.dat' using 12:3 ") != std::string::npos);
  CHECK(gp.find("'rao_heave_V10kn.dat' using 14:7 ") != std::string::npos);
  // the data's omega_e is omega - k V cos(mu) of R815 ch.2.2, checked on its own from the row's
  // omega (deep water, k = omega^2/g): head seas omega + omega^2 V/g, beam seas omega
  std::istringstream in(content(files, "rao_heave_V10kn.dat"));
  std::string line;
  int rows = 0;
  const double v = 10.0 * 1852.0 / 3600.0, g = 9.81;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream row(line);
    std::vector<double> c;
    double x = 0.0;
    while (row >> x) c.push_back(x);
    REQUIRE(c.size() == 14);
    const double om = c[0];
    CHECK(c[11] == doctest::Approx(om + om * om * v / g).epsilon(1e-7));  // 8 printed digits
    CHECK(c[13] == doctest::Approx(om).epsilon(1e-7));
    ++rows;
  }
  CHECK(rows == 5);
}

TEST_CASE("plots: gnuplot runs several scripts at once and counts and logs a failing script by name") {
  // guards issue 18 item 11 (one gnuplot process after the other)
  if (!report::gnuplot_available()) {
    MESSAGE("gnuplot is not on PATH: skipped");
    return;
  }
  const fs::path dir = fs::temp_directory_path() / ("seastrip_gnuplot_par_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::vector<report::OutputFile> files;
  for (int i = 0; i < 5; ++i) {
    // each script sleeps 1 s (gnuplot's pause) and writes its mark
    files.push_back({fmt_name(i), "pause 1\nset print 'mark" + std::to_string(i) + ".txt'\nprint 1\n"});
  }
  files.push_back({"broken.gp", "plot no_such_function(x)\n"});
  report::write_atomically(dir, files);
  const auto t0 = std::chrono::steady_clock::now();
  const auto g = report::run_gnuplot(dir, files, 6);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  CHECK(g.scripts == 6);
  CHECK(g.failed == 1);
  for (int i = 0; i < 5; ++i) CHECK(fs::exists(dir / ("mark" + std::to_string(i) + ".txt")));
  // five 1-s pauses side by side: well under the 5 s they take one after the other (margin for a
  // loaded machine: 3.5 s)
  CHECK(seconds < 3.5);
  std::ifstream log(dir / "gnuplot.log");
  std::ostringstream text;
  text << log.rdbuf();
  CHECK(text.str().find("== broken.gp\n") != std::string::npos);
  CHECK(text.str().find("== s0.gp") == std::string::npos);  // silent scripts leave nothing
  CHECK(!fs::exists(dir / "broken.gp.log"));
  fs::remove_all(dir);
}
