// bench_motions.cpp — time the chain through ch.7 (ch.2 build, ch.3 2-D at wave frequencies, ch.5,
// ch.6, ch.7) for a Wigley-type hull; median of repetitions, one core. Results: bench/README.md.
// usage: bench_motions [repetitions]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "ch05_hydromechanics/ch05_hydromechanics.hpp"
#include "ch06_wave_loads/ch06_wave_loads.hpp"
#include "ch07_motions/ch07_motions.hpp"
#include "deck/parse.hpp"

using namespace seastrip;
using Clock = std::chrono::steady_clock;

namespace {

std::string deck_text(int n_stations, int n_omega) {
  const double L = 100.0, B = 12.0, T = 6.0;
  std::string d = fmt::format("TITLE bench\nLPP {}\nBREADTH {}\nDRAUGHT {}\nKG 4.5\nGYRADII 4.2 25 25\n", L, B, T);
  for (int i = 0; i < n_stations; ++i) {
    const double x = L * i / (n_stations - 1.0), xi = 2.0 * x / L - 1.0;
    d += fmt::format("STATION {:.5f}", x);
    for (int j = 0; j <= 10; ++j) {
      const double z = T * j / 10.0, zeta = 1.0 - z / T;
      d += fmt::format(" {:.6f} {:.6f}", 0.5 * B * (1.0 - zeta * zeta) * (1.0 - xi * xi) * (1.0 + 0.2 * xi * xi), z);
    }
    d += "\n";
  }
  d += "SPEEDS KNOTS 0 10 20\nHEADINGS 0 30 60 90 120 150 180\n";
  d += fmt::format("OMEGA_RANGE 0.2 {:.6f} 0.05\n", 0.2 + 0.05 * (n_omega - 1));
  return d;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

struct Times {
  double ch02 = 0, ch03 = 0, ch05 = 0, ch06 = 0, ch07 = 0;
  [[nodiscard]] double total() const { return ch02 + ch03 + ch05 + ch06 + ch07; }
};

Times time_case(int n_stations, int n_omega, int reps) {
  Diagnostics diag;
  const deck::Deck d = deck::read_deck_from_text("bench.dat", deck_text(n_stations, n_omega), diag);
  if (diag.n_errors() > 0) {
    std::fputs(diag.render().c_str(), stderr);
    std::exit(1);
  }
  std::vector<double> t2, t3, t5, t6, t7;
  auto ms = [](Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
  };
  for (int r = 0; r < reps; ++r) {
    Diagnostics dg;
    const auto a = Clock::now();
    const ch02::Ship ship = ch02::build_ship(d, dg);
    const ch02::Conditions cond = ch02::build_conditions(d, ship, dg);
    const auto b = Clock::now();
    const auto lewis = ch03::lewis_forms(ship, dg);
    ch03::FrequencyRange range = ch05::encounter_range(ship, cond, {});  // ch.3's table, as the pipeline's
    for (double w : cond.frequencies.omegas) range.add(w);
    const ch03::SectionTable table(ship, lewis, range, {}, dg);
    const auto sec = table.coefficients_at(cond.frequencies.omegas);
    const auto c = Clock::now();
    const auto co = ch05::ship_coefficients(ship, lewis, table, cond, {}, dg);
    const auto e = Clock::now();
    const auto wl = ch06::wave_loads(ship, lewis, cond, co, {});
    const auto f = Clock::now();
    const auto rao = ch07::motions(ship, co, wl);
    const auto g = Clock::now();
    t2.push_back(ms(a, b));
    t3.push_back(ms(b, c));
    t5.push_back(ms(c, e));
    t6.push_back(ms(e, f));
    t7.push_back(ms(f, g));
    if (sec.n_sections() == 0 || rao.motion.empty()) std::exit(2);
  }
  return {median(t2), median(t3), median(t5), median(t6), median(t7)};
}

}  // namespace

int main(int argc, char** argv) {
  const int reps = argc > 1 ? std::max(1, std::atoi(argv[1])) : 11;
  time_case(5, 4, 1);  // warm-up: ch03 builds its multipole tables once per process
  std::printf("stations omegas speeds headings |   ch02   ch03   ch05   ch06   ch07 |  total [ms], median of %d\n",
              reps);
  for (auto [ns, nw] : {std::pair{21, 40}, std::pair{11, 40}, std::pair{41, 40}, std::pair{21, 20}, std::pair{21, 80}}) {
    const Times t = time_case(ns, nw, reps);
    std::printf("%8d %6d %6d %8d | %6.2f %6.2f %6.2f %6.2f %6.2f | %6.2f\n", ns, nw, 3, 7, t.ch02, t.ch03, t.ch05,
                t.ch06, t.ch07, t.total());
  }
  return 0;
}
