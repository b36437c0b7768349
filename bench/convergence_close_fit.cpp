// bench/convergence_close_fit.cpp — convergence of the close-fit coefficients (R815 ch.3, Frank's
// 1967 method, close_fit.cpp) with the number of panels on the half contour, for the default of the
// deck card CLOSE_FIT_PANELS (issue 23; the table of manual/ch03_close_fit.md).  Not a benchmark:
// it prints, per section and panel count, the largest difference over xi = omega^2 B/(2g) in
// 0.05..5 (16 values, the range of ship sections in ch.3/ch.5) of each coefficient from the
// 256-panel (and the 128-panel) result, relative to that coefficient's range over the xi values
// (M22, N22, M33, N33, M44, N44, M24 about O), and the CPU time per solve.  Fixed panel count (no
// refinement by the energy check), graded as in the ship path.
//
// Usage: convergence_close_fit
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

#include "ch03_potential_2d/close_fit.hpp"

namespace {

using seastrip::ch03::CloseFitOptions;
using seastrip::ch03::ContourPoint;
using seastrip::ch03::SectionHydrodynamics;

constexpr double rho = 1025.0, g = 9.81;

struct Shape {
  std::string name;
  std::vector<ContourPoint> contour;  // half-breadth, depth below the waterline; keel to waterline
};

// Series 60 C_B = 0.80 parent (decks/series60_cb080, L_pp 130 m, T = 8 m): Todd stations 10
// (midship), 16 and 19 from the deck's offsets (half-breadth at heights above the base).
std::vector<ContourPoint> from_offsets(const std::vector<std::array<double, 2>>& yz, double draught) {
  std::vector<ContourPoint> c{{0.0, draught}};
  for (const auto& p : yz) {
    if (p[1] > draught) break;
    c.push_back({p[0], draught - p[1]});
  }
  return c;
}

std::vector<Shape> shapes() {
  std::vector<ContourPoint> wigley;
  for (int i = 0; i <= 20; ++i) {
    const double d = 12.5 * (1.0 - i / 20.0);
    wigley.push_back({10.0 * (1.0 - (d / 12.5) * (d / 12.5)), d});
  }
  return {
      {"box B/T 4", {{0.0, 5.0}, {10.0, 5.0}, {10.0, 0.0}}},
      {"triangle B/T 2", {{0.0, 10.0}, {10.0, 0.0}}},
      {"Wigley B/T 1.6", wigley},
      {"S60 st. 10",
       from_offsets({{{8.5, 0.0}}, {{9.7, 0.6}}, {{10.0, 2.0}}, {{10.0, 4.0}}, {{10.0, 6.0}}, {{10.0, 8.0}}}, 8.0)},
      {"S60 st. 16",
       from_offsets({{{4.131, 0.0}}, {{6.0625, 0.6}}, {{7.26, 2.0}}, {{8.31, 4.0}}, {{9.0, 6.0}}, {{9.41, 8.0}}}, 8.0)},
      {"S60 st. 19",
       from_offsets({{{0.3825, 0.0}}, {{1.0185, 0.6}}, {{1.3, 2.0}}, {{1.66, 4.0}}, {{2.63, 6.0}}, {{5.03, 8.0}}}, 8.0)},
  };
}

using Coefs = std::array<double, 7>;

Coefs coefs(const SectionHydrodynamics& r) {
  return {r.sway.added_mass, r.sway.damping, r.heave.added_mass,    r.heave.damping,
          r.roll.added_mass, r.roll.damping, r.sway_roll_added_mass};
}

std::vector<Coefs> run(const Shape& s, int n, double& cpu) {
  CloseFitOptions o;
  o.n_segments = n;
  o.energy_target = 1e9;  // fixed panel count
  o.max_panels = 100000;  // never the infinite-frequency limit here
  const double breadth = 2.0 * s.contour.back().x;
  std::vector<Coefs> out;
  const std::clock_t t0 = std::clock();
  for (int i = 0; i < 16; ++i) {
    const double xi = 0.05 * std::pow(100.0, i / 15.0);
    out.push_back(
        coefs(seastrip::ch03::solve_section_close_fit(s.contour, std::sqrt(2.0 * g * xi / breadth), rho, g, o)));
  }
  cpu = static_cast<double>(std::clock() - t0) / CLOCKS_PER_SEC / 16.0;
  return out;
}

// largest difference over xi of each coefficient from ref, relative to ref's range over xi
// (by_range) or to its largest magnitude; the worst of the 7
double worst(const std::vector<Coefs>& a, const std::vector<Coefs>& ref, int& which, bool by_range) {
  double w = 0.0;
  for (std::size_t c = 0; c < 7; ++c) {
    double lo = 1e300, hi = -1e300, mag = 0.0, d = 0.0;
    for (std::size_t i = 0; i < ref.size(); ++i) {
      lo = std::min(lo, ref[i][c]);
      hi = std::max(hi, ref[i][c]);
      mag = std::max(mag, std::fabs(ref[i][c]));
      d = std::max(d, std::fabs(a[i][c] - ref[i][c]));
    }
    const double sc = by_range ? hi - lo : mag;
    const double e = sc > 0.0 ? d / sc : 0.0;
    if (e > w) {
      w = e;
      which = static_cast<int>(c);
    }
  }
  return w;
}

}  // namespace

int main() {
  const char* names[] = {"M22", "N22", "M33", "N33", "M44", "N44", "M24"};
  const std::vector<int> counts{16, 24, 32, 48, 64, 96, 128};
  std::vector<double> cpu_sum(counts.size(), 0.0);
  std::vector<std::vector<std::vector<Coefs>>> all;  // [shape][count], then 256
  const std::vector<Shape> list = shapes();
  for (const Shape& s : list) {
    std::vector<std::vector<Coefs>> res;
    for (std::size_t k = 0; k < counts.size(); ++k) {
      double cpu = 0.0;
      res.push_back(run(s, counts[k], cpu));
      cpu_sum[k] += cpu;
    }
    double cpu_ref = 0.0;
    res.push_back(run(s, 256, cpu_ref));
    all.push_back(std::move(res));
  }
  for (const bool by_range : {false, true}) {
    std::printf(
        "\nlargest difference over xi 0.05-5 of M22 N22 M33 N33 M44 N44 M24 from 256 panels, of each "
        "coefficient's %s [%%] (which coefficient); in brackets: from 128 panels\n\n| section |",
        by_range ? "range over xi" : "largest magnitude over xi");
    for (int n : counts) std::printf(" %d |", n);
    std::printf("\n|---|");
    for (std::size_t i = 0; i < counts.size(); ++i) std::printf("---:|");
    std::printf("\n");
    for (std::size_t s = 0; s < list.size(); ++s) {
      std::printf("| %s |", list[s].name.c_str());
      for (std::size_t k = 0; k < counts.size(); ++k) {
        int w256 = 0, w128 = 0;
        const double e256 = worst(all[s][k], all[s].back(), w256, by_range);
        const double e128 = worst(all[s][k], all[s][counts.size() - 1], w128, by_range);
        std::printf(" %.2f %s (%.2f) |", 100.0 * e256, names[w256], 100.0 * e128);
      }
      std::printf("\n");
    }
  }
  std::printf("| CPU ms per solve (mean of the sections) |");
  for (std::size_t k = 0; k < counts.size(); ++k) std::printf(" %.2f |", 1e3 * cpu_sum[k] / 6.0);
  std::printf("\n");
  return 0;
}
