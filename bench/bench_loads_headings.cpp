// bench_loads_headings.cpp — time of a run with ch.8 loads and ch.11 spectra both on, against the
// number of headings (issue 27 item 3: ch.11's recomputation of the loads per sea state, speed and
// heading zero-filled the loads of ALL cases at every call, so the time grew with headings^2:
// 6 -> 96 headings took 1.6 s -> 246 s). Deck: the merchant hull of bench/make_decks.py with 41
// stations, 8 speeds, 20 frequencies, 2 long-crested JONSWAP sea states, OUTPUT loads, bilge keels
// (ch.11 re-solves the roll per sea state and recomputes the loads for it). One thread, one run
// per heading count (these are seconds, not milliseconds); wall time per chapter and the process
// CPU time of the whole run (std::clock: steadier than the wall time on a shared machine).
// Results: bench/README.md.
// usage: bench_loads_headings [largest heading count, default 48]
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "deck/parse.hpp"
#include "pipeline.hpp"

using namespace seastrip;

namespace {

std::string deck_text(int n_headings) {
  const double L = 150.0, B = 24.0, T = 9.0, D = 14.0;
  std::string d = fmt::format(
      "TITLE loads bench\nLPP {}\nBREADTH {}\nDRAUGHT {}\nDEPTH {}\nKG 9.5\n"
      "GYRADII 8.4 37.5 37.5\nBILGE_KEEL 40.0 0.5 75.0\nOUTPUT loads\n",
      L, B, T, D);
  const int n_stations = 41;
  for (int i = 0; i < n_stations; ++i) {
    const double x = L * i / (n_stations - 1.0), xi = 2.0 * x / L - 1.0;
    const double f = 1.0 - xi * xi * xi * xi;
    d += fmt::format("STATION {:.3f}", x);
    for (int j = 0; j < 9; ++j) {
      const double z = T * j / 8.0, zeta = 1.0 - z / T;
      d += fmt::format(" {:.4f} {:.3f}", 0.5 * B * f * (1.0 - zeta * zeta * zeta * zeta * zeta * zeta), z);
    }
    d += fmt::format(" {:.4f} {:.3f}\n", 0.5 * B * f, D);
  }
  d += "SPEEDS KNOTS 0 3 6 9 12 15 18 21\nHEADINGS";
  for (int h = 0; h < n_headings; ++h) d += fmt::format(" {:.4f}", 180.0 * h / (n_headings - 1.0));
  d += "\nOMEGA_RANGE 0.2 1.34 0.06\nSPECTRUM sea1 JONSWAP 2.0 8.0\nSPECTRUM sea2 JONSWAP 4.0 10.0\n";
  return d;
}

}  // namespace

int main(int argc, char** argv) {
  const int largest = argc > 1 ? std::atoi(argv[1]) : 48;
  std::printf("| headings | ch.8 wall [s] | ch.11 wall [s] | ch.2-11 wall [s] | CPU [s] | CPU per heading [s] |\n");
  std::printf("|---:|---:|---:|---:|---:|---:|\n");
  for (int nh = 6; nh <= largest; nh *= 2) {
    Diagnostics diag;
    const deck::Deck d = deck::read_deck_from_text("bench.dat", deck_text(nh), diag);
    if (diag.n_errors() > 0) {
      std::fputs(diag.render().c_str(), stderr);
      return 1;
    }
    std::vector<std::pair<std::string, double>> timings;
    RunOptions o;
    o.threads = 1;
    o.timings = &timings;
    const std::clock_t c0 = std::clock();
    const Results r = run_case(d, diag, o);
    const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    double ch08 = 0.0, ch11 = 0.0, total = 0.0;
    for (const auto& [chapter, s] : timings) {
      if (chapter.rfind("ch.8 ", 0) == 0) ch08 = s;
      if (chapter.rfind("ch.11 ", 0) == 0) ch11 = s;
      total += s;
    }
    if (r.structural_loads.empty() || r.statistics.roll.empty()) {
      std::fprintf(stderr, "bench: loads or the irregular roll iteration missing\n");
      return 1;
    }
    std::printf("| %d | %.2f | %.2f | %.2f | %.2f | %.3f |\n", nh, ch08, ch11, total, cpu, cpu / nh);
    std::fflush(stdout);
  }
  return 0;
}
