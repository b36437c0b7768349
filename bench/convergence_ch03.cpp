// bench/convergence_ch03.cpp — prints the convergence tables of manual/ch03_potential_coefficients.md
// ("Convergence"): the 2-D coefficients of two Lewis forms at xi_b = 0.5, 2, 8 with a fixed number
// of multipoles N = 5, 10, 20, 40 (MultipoleOptions{N, 0}: default collocation nodes for that N),
// B = 1, rho = 1, g = 9.81.  Not a benchmark: it makes the manual's table reproducible.
//
// Usage: convergence_ch03 > table.md
#include <cmath>
#include <cstdio>
#include <utility>

#include "ch03_potential_2d/lewis.hpp"
#include "ch03_potential_2d/multipole.hpp"

int main() {
  using namespace seastrip::ch03;
  const double rho = 1.0, g = 9.81, breadth = 1.0;
  for (const auto& [h0, sigma] : {std::pair{1.0, 0.7}, std::pair{1.6, 0.95}}) {
    const double draught = breadth / (2.0 * h0);
    const LewisForm f = lewis_form(breadth, draught, sigma * breadth * draught);
    std::printf("H0 = %g, sigma = %g (a1 = %.4f, a3 = %.4f)\n\n", h0, sigma, f.a1, f.a3);
    std::printf(
        "| xi_b | N | M33'/(rho B^2) | N33'/(rho B^2 w) | M22'/(rho B^2) | N22'/(rho B^2 w) | "
        "M44'/(rho B^4) | energy error |\n|---|---|---|---|---|---|---|---|\n");
    for (const double xi : {0.5, 2.0, 8.0}) {
      const double w = std::sqrt(2.0 * g * xi / breadth);
      for (const int n : {5, 10, 20, 40}) {
        MultipoleOptions o;
        o.n_multipoles = n;
        const SectionHydrodynamics r = solve_section(f, w, rho, g, o);
        std::printf("| %g | %d | %.7f | %.7f | %.7f | %.7f | %.8f | %.1e |\n", xi, n, r.heave.added_mass,
                    r.heave.damping / w, r.sway.added_mass, r.sway.damping / w, r.roll.added_mass, r.energy_error);
      }
    }
    std::printf("\n");
  }
  return 0;
}
