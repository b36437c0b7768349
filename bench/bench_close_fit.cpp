// bench/bench_close_fit.cpp — CPU time per close-fit solve (sway + heave + roll of one section at
// one frequency, R815 ch.3 with Frank's 1967 method), the current solver against the session-3
// solver (bench/reference/close_fit_session3.inc) in one run, alternating repetitions, and the
// current solver's time and convergence against the number of panels (issue 23).
// One thread; each section is solved at all frequencies in turn, as ch.3/ch.5 do.
// CPU time of the process (std::clock), so a loaded machine inflates it less than wall time.
//
// Usage: bench_close_fit [repetitions=5]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <functional>
#include <vector>

#include "ch03_potential_2d/close_fit.hpp"
#include "reference/close_fit_session3.inc"

namespace {

using seastrip::ch03::CloseFitOptions;
using seastrip::ch03::ContourPoint;
using seastrip::ch03::SectionHydrodynamics;

constexpr double rho = 1025.0, g = 9.81, breadth = 20.0;

std::vector<std::vector<ContourPoint>> sections() {
  std::vector<ContourPoint> wigley;
  for (int i = 0; i <= 20; ++i) {
    const double d = 12.5 * (1.0 - i / 20.0);
    wigley.push_back({10.0 * (1.0 - (d / 12.5) * (d / 12.5)), d});
  }
  const auto lewis = seastrip::ch03::lewis_offsets(seastrip::ch03::lewis_form(20.0, 8.0, 0.9 * 20.0 * 8.0), 16);
  return {{{0.0, 5.0}, {10.0, 5.0}, {10.0, 0.0}}, {{0.0, 10.0}, {10.0, 0.0}}, wigley, lewis};
}

std::vector<double> omegas(double xi_max, int n) {
  std::vector<double> w;
  for (int i = 0; i < n; ++i) {
    const double xi = 0.05 * std::pow(xi_max / 0.05, static_cast<double>(i) / (n - 1));
    w.push_back(std::sqrt(2.0 * g * xi / breadth));
  }
  return w;
}

using Solver = std::function<SectionHydrodynamics(const std::vector<ContourPoint>&, double, const CloseFitOptions&)>;

double cpu_per_solve(const Solver& solve, const std::vector<double>& w, int n_segments, double& sink) {
  CloseFitOptions o;
  o.n_segments = n_segments;
  o.energy_target = 1.0;  // fixed panel count
  const auto shapes = sections();
  const std::clock_t t0 = std::clock();
  std::size_t count = 0;
  for (const auto& s : shapes) {
    for (const double om : w) {
      const SectionHydrodynamics r = solve(s, om, o);
      sink += r.heave.added_mass + r.sway_roll_added_mass;
      ++count;
    }
  }
  return static_cast<double>(std::clock() - t0) / CLOCKS_PER_SEC / static_cast<double>(count);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  const int reps = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  const Solver now = [](const std::vector<ContourPoint>& c, double w, const CloseFitOptions& o) {
    return seastrip::ch03::solve_section_close_fit(c, w, rho, g, o);
  };
  const Solver old = [](const std::vector<ContourPoint>& c, double w, const CloseFitOptions& o) {
    return seastrip::ch03::session3::solve_section_close_fit(c, w, rho, g, o);
  };
  double sink = 0.0;
  std::printf(
      "close-fit CPU time per solve, 4 sections (box, triangle, Wigley, Lewis H0 1.25 sigma 0.9), "
      "median of %d repetitions\n\n",
      reps);
  std::printf("| frequencies | panels | session 3 [ms] | now [ms] | ratio |\n|---|---:|---:|---:|---:|\n");
  for (const double xi_max : {5.0, 50.0}) {
    const std::vector<double> w = omegas(xi_max, 40);
    std::vector<double> t_old, t_new;
    for (int r = 0; r < reps; ++r) {
      t_old.push_back(cpu_per_solve(old, w, 32, sink));
      t_new.push_back(cpu_per_solve(now, w, 32, sink));
    }
    std::printf("| 40, xi 0.05-%g | 32 | %.3f | %.3f | %.2f |\n", xi_max, 1e3 * median(t_old), 1e3 * median(t_new),
                median(t_old) / median(t_new));
  }
  std::printf("\n| panels | now [ms per solve], 40 xi 0.05-5 |\n|---:|---:|\n");
  for (const int n : {16, 24, 32, 48, 64, 96, 128}) {
    std::vector<double> t;
    for (int r = 0; r < std::max(1, reps / 2); ++r) t.push_back(cpu_per_solve(now, omegas(5.0, 40), n, sink));
    std::printf("| %d | %.3f |\n", n, 1e3 * median(t));
  }
  std::printf("(checksum %.6g)\n", sink);
  return 0;
}
