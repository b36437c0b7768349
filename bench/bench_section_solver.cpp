// bench/bench_section_solver.cpp — solves per second of the 2-D multipole section solver
// (R815 ch.3.2-3.4: sway + heave + roll of one Lewis section at one frequency = one solve).
// One thread; a fixed mix of ship-like Lewis forms (H0 0.6 .. 2.5, sigma 0.60 .. 0.95) and
// xi_b = omega^2 B/(2g) from 0.05 to 5.  Prints the median of several repetitions and the CPU.
//
// Usage: bench_section_solver [repetitions=7]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "ch03_potential_2d/lewis.hpp"
#include "ch03_potential_2d/multipole.hpp"

namespace {

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      return colon == std::string::npos ? line : line.substr(colon + 2);
    }
  }
  return "unknown CPU";
}

}  // namespace

int main(int argc, char** argv) {
  using seastrip::ch03::lewis_form;
  using seastrip::ch03::LewisForm;
  const int repetitions = argc > 1 ? std::max(1, std::atoi(argv[1])) : 7;
  const double rho = 1025.0, g = 9.81, breadth = 20.0;

  std::vector<LewisForm> forms;
  for (const double h0 : {0.6, 0.8, 1.0, 1.3, 1.6, 2.0, 2.5}) {
    for (const double sigma : {0.60, 0.75, 0.85, 0.95}) {
      const double draught = breadth / (2.0 * h0);
      forms.push_back(lewis_form(breadth, draught, sigma * breadth * draught));
    }
  }
  std::vector<double> omegas;
  constexpr int n_xi = 25;
  for (int i = 0; i < n_xi; ++i) {
    const double xi = 0.05 + (5.0 - 0.05) * i / (n_xi - 1);
    omegas.push_back(std::sqrt(2.0 * g * xi / breadth));
  }

  // warm-up (also builds the rule tables)
  double sink = 0.0;
  for (const auto& f : forms) {
    for (const double w : omegas) sink += seastrip::ch03::solve_section(f, w, rho, g).heave.added_mass;
  }

  const std::size_t n_per_rep = forms.size() * omegas.size() * 8;
  std::vector<double> rates;
  for (int r = 0; r < repetitions; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < 8; ++k) {
      for (const auto& f : forms) {
        for (const double w : omegas) {
          const auto res = seastrip::ch03::solve_section(f, w, rho, g);
          sink += res.heave.added_mass + res.sway.damping + res.roll.added_mass;
        }
      }
    }
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    rates.push_back(static_cast<double>(n_per_rep) / s);
  }
  std::sort(rates.begin(), rates.end());
  std::printf("seastrip ch.3 section solver: %zu solves per repetition (%zu forms x %zu xi_b in 0.05..5)\n", n_per_rep,
              forms.size(), omegas.size());
  std::printf("median %.0f solves/s on one thread (min %.0f, max %.0f, %d repetitions)\n", rates[rates.size() / 2],
              rates.front(), rates.back(), repetitions);
  std::printf("machine: %s\n", cpu_model().c_str());
  std::printf("(checksum %.6g)\n", sink);
  return 0;
}
