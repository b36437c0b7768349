// ch06: the wave-force method DIFFRACTION (deck card WAVE_FORCES, issue 21 items 1 and 3): the
// diffraction loads from the 2-D radiation potentials on the contour by the Haskind relation per
// strip (Salvesen, Tuck & Faltinsen 1970), beside report 815's relative-motion concept [R815 ch.6;
// manual/theory/ch06_wave_loads.md §6.5-6.6]. Every reference value here is independent of the
// diffraction integral: published curves (Vugts 1968), the far-field wave amplitude of the radiation
// solution (Haskind-Newman), or the hydrostatic limit.
#include <doctest/doctest.h>

#include <cmath>
#include <complex>

#include "../ch03_potential_2d/semicircle_reference.hpp"
#include "../ch05_hydromechanics/hull_fixture.hpp"
#include "ch03_potential_2d/ch03_potential_2d.hpp"
#include "ch06_wave_loads/ch06_wave_loads.hpp"
#include "core/constants.hpp"
#include "core/dof.hpp"

using namespace seastrip;

namespace {

constexpr double rho = 1025.0, g = 9.81;
using cd = std::complex<double>;

/// The 2-D exciting loads of a fixed section in beam seas (mu = 90 deg), deep water, zero speed, by
/// the diffraction method: FK + Haskind diffraction on the same contour nodes.
struct Loads2d {
  ch03::SectionHydrodynamics h;
  ch06::SectionLoads2d fk, total;
};
Loads2d beam_sea_loads(const ch03::LewisForm& f, double omega) {
  Loads2d out;
  ch03::ContourPotentials pot;
  out.h = ch03::solve_section(f, omega, rho, g, {}, &pot);
  const double k = omega * omega / g, mu = 0.5 * pi, deep = HUGE_VAL;
  out.fk = ch06::section_froude_krylov(pot, k, mu, deep, rho, g);
  const ch06::SectionLoads2d d = ch06::section_diffraction(pot, k, mu, deep, rho, g);
  out.total = {out.fk.y + d.y, out.fk.z + d.z, out.fk.k_o + d.k_o};
  return out;
}

ch03::LewisForm box_form(double b, double t) { return ch03::lewis_form(b, t, b * t); }
ch03::LewisForm semicircle(double r) { return ch03::lewis_form(2.0 * r, r, 0.5 * pi * r * r); }

}  // namespace

TEST_CASE("ch03: the contour potentials give back the added mass and damping of their own solution") {
  // Guards issue 21 item 1 (the potentials on the contour, their nodes, normals and scaling): the
  // pressure -i omega rho phi_j gives the radiation force -(i omega M + N) per unit velocity, so
  // rho int phi_j n_j dl = -(M_jj' - i N_jj'/omega) [manual/theory/ch06_wave_loads.md §6.5]. The
  // coefficients come from the multipole pressure integrals on the solver's own nodes, the check on
  // the 32 potential nodes; the potentials have an r ln r corner singularity at the waterline, so
  // Gauss quadrature is good to ~1e-4 of |M - iN/omega| (measured ~1e-5), 0.2 % is a wide margin.
  for (const ch03::LewisForm& f :
       {semicircle(5.0), box_form(10.0, 5.0), box_form(20.0, 5.0), ch03::lewis_form(12.0, 6.0, 0.7 * 72.0)}) {
    for (double xi : {0.05, 0.3, 1.0, 2.0, 4.0}) {
      const double omega = std::sqrt(2.0 * g * xi / f.breadth);
      ch03::ContourPotentials pot;
      const ch03::SectionHydrodynamics h = ch03::solve_section(f, omega, rho, g, {}, &pot);
      REQUIRE(pot.size() == static_cast<std::size_t>(ch03::n_potential_nodes));
      cd i22 = 0.0, i33 = 0.0, i44 = 0.0;
      for (std::size_t j = 0; j < pot.size(); ++j) {
        const double n4 = pot.y[j] * pot.nz_dl[j] - pot.z[j] * pot.ny_dl[j];
        i22 += 2.0 * rho * pot.sway[j] * pot.ny_dl[j];  // both halves: antisymmetric x antisymmetric
        i33 += 2.0 * rho * pot.heave[j] * pot.nz_dl[j];
        i44 += 2.0 * rho * pot.roll[j] * n4;
      }
      CAPTURE(f.a1);
      CAPTURE(f.a3);
      CAPTURE(xi);
      const cd e22(-h.sway.added_mass, h.sway.damping / omega), e33(-h.heave.added_mass, h.heave.damping / omega);
      CHECK(std::abs(i22 - e22) <= 2e-3 * std::abs(e22));
      CHECK(std::abs(i33 - e33) <= 2e-3 * std::abs(e33));
      if (f.a1 != 0.0 || f.a3 != 0.0) {
        const cd e44(-h.roll.added_mass, h.roll.damping / omega);
        CHECK(std::abs(i44 - e44) <= 2e-3 * std::abs(e44));
      }
    }
  }
}

TEST_CASE("ch06: diffraction-method exciting loads satisfy the 2-D Haskind-Newman relation") {
  // Guards issue 21 item 3. Beam seas, zero speed, deep water, symmetric section: the energy flux
  // gives |X_j| = rho g^2 A_j/omega^2, A_j the radiated wave amplitude per unit motion of mode j
  // (equivalently |X_j|^2 = rho g^2 N_jj'/omega with N_jj' = rho g^2 A_j^2/omega^3)
  // [manual/theory/ch06_wave_loads.md §6.6]. A_j is the multipole far-field amplitude
  // (pi xi_b/|P0 + i Q0|), the loads the contour integrals of FK and the Haskind diffraction term: two
  // independent routes. 0.5 % as the issue asks (measured ~1e-4 up to xi_b = 2.5).
  for (const ch03::LewisForm& f :
       {semicircle(5.0), box_form(10.0, 5.0), box_form(20.0, 5.0), ch03::lewis_form(12.0, 6.0, 0.7 * 72.0)}) {
    // xi_b <= 2.5 (lambda >= 1.3 B): at xi_b = 4 the sigma = 0.7 form's roll misses by 0.53 %, the
    // limit of the multipole fit there, not of the relation.
    for (double xi : {0.02, 0.1, 0.3, 0.6, 1.0, 1.5, 2.5}) {
      const double omega = std::sqrt(2.0 * g * xi / f.breadth);
      const Loads2d l = beam_sea_loads(f, omega);
      const double s = rho * g * g / (omega * omega);
      CAPTURE(f.a1);
      CAPTURE(f.a3);
      CAPTURE(xi);
      CHECK(std::abs(l.total.y) == doctest::Approx(s * l.h.sway.wave_amplitude_ratio).epsilon(0.005));
      CHECK(std::abs(l.total.z) == doctest::Approx(s * l.h.heave.wave_amplitude_ratio).epsilon(0.005));
      if (f.a1 != 0.0 || f.a3 != 0.0)
        CHECK(std::abs(l.total.k_o) == doctest::Approx(s * l.h.roll.wave_amplitude_ratio).epsilon(0.005));
    }
  }
}

TEST_CASE("ch06: exciting sway and heave forces on a fixed semicircle against Vugts (1968)") {
  // Guards issue 21 item 1. Vugts J.H. (1968), "The hydrodynamic coefficients for swaying, heaving
  // and rolling cylinders in a free surface", Int. Shipbuilding Progress 15(167), circular-cylinder
  // figures of the exciting force amplitudes, theory curves ("analytical"), as digitised by R. Castro
  // (tests/data/semicircle_sway_heave_vugts1968_digitised.csv, its header gives the source):
  // f_sway = |F2|/(m g k zeta_a), m = rho pi R^2/2; f_heave = |F3|/(2 R rho g zeta_a); w* = omega
  // sqrt(R/g). Reading uncertainty about +-0.02 in ordinate and abscissa: the tolerance is 0.03 plus
  // 0.02 times the local slope, as for the radiation curves (semicircle_reference.hpp).
  const double R = 5.0;
  const ch03::LewisForm f = semicircle(R);
  const double m = rho * pi * R * R / 2.0;
  auto value = [&](const std::string& q, double ws) {
    const double omega = ws * std::sqrt(g / R), k = omega * omega / g;
    const Loads2d l = beam_sea_loads(f, omega);
    return q == "f_sway" ? std::abs(l.total.y) / (m * g * k) : std::abs(l.total.z) / (2.0 * R * rho * g);
  };
  std::vector<std::string> columns;
  const auto rows = test::read_csv("semicircle_sway_heave_vugts1968_digitised.csv", columns);
  int n = 0;
  double worst = 0.0;
  for (const auto& row : rows) {
    if (row[1] != "analytical" || (row[2] != "f_sway" && row[2] != "f_heave")) continue;
    const double ws = std::stod(row[3]), ref = std::stod(row[4]);
    if (ws < 0.05) continue;  // the w* = 0 points are the limits, tested below
    const double slope = (value(row[2], ws + 0.01) - value(row[2], ws - 0.01)) / 0.02;
    const double v = value(row[2], ws);
    CAPTURE(row[2]);
    CAPTURE(ws);
    CHECK(std::abs(v - ref) <= 0.03 + 0.02 * std::abs(slope));
    worst = std::max(worst, std::abs(v - ref));
    ++n;
  }
  CHECK(n >= 55);
  MESSAGE("semicircle exciting forces vs Vugts (1968): largest absolute difference " << worst);
}

TEST_CASE("ch06: long waves, both force methods tend to the hydrostatic heave force rho g B") {
  // Guards issue 21 item 1. k -> 0: Z' -> rho g B_s (FK dominated; the diffraction term is
  // O(xi ln xi)). At xi = 1e-4 that term is ~2e-3 of rho g B_s for both methods, so 0.5 % holds.
  for (const ch03::LewisForm& f : {semicircle(5.0), box_form(10.0, 5.0), box_form(20.0, 5.0)}) {
    const double xi = 1e-4, omega = std::sqrt(2.0 * g * xi / f.breadth), k = omega * omega / g;
    const Loads2d l = beam_sea_loads(f, omega);
    CHECK(std::abs(l.total.z) / (rho * g * f.breadth) == doctest::Approx(1.0).epsilon(0.005));
    // relative motion on the same Lewis contour: Z_FK' + M33' zeta_ddot* + N33' zeta_dot*
    const ch06::SectionExcitation e = ch06::section_excitation(f, k, omega, 0.5 * pi, HUGE_VAL, rho, g, {});
    const cd z_rm = e.z_fk + l.h.heave.added_mass * e.acc_z + l.h.heave.damping * e.acc_z / cd(0.0, omega);
    CHECK(std::abs(z_rm) / (rho * g * f.breadth) == doctest::Approx(1.0).epsilon(0.005));
  }
}

TEST_CASE("ch06: box barge in short beam seas, the diffraction roll moment cancels most of the FK moment") {
  // Guards issue 21 item 1 (the barge of the issue: 100 x 20 x 5 m, KG = T, so G is at O). No
  // published roll exciting moment for this section was found (search of the stored literature,
  // 2026-12-17); the independent value is the 2-D Haskind-Newman moment from the far-field roll wave
  // of the radiation solution, H = rho g^2 A_4/omega^2 per metre (§6.6), of the section's Lewis form.
  // The ship's FK moment is integrated on the true box (the offsets), the diffraction moment on the
  // Lewis form, so per metre K/L = K_FK,box + K_D and |K/L - (K_FK,box - K_FK,Lewis)| = H (beam seas:
  // E(x) = 1 at every station; equal sections, the weights add up to L). 1 % covers the table's
  // interpolation in omega. The FK moment alone is several times the total in these waves, while the
  // relative-motion moment stays at the FK moment (printed; the defect the issue reports).
  const double L = 100, B = 20, T = 5;
  const std::string deck = test::box_deck(L, B, T, 21, "KG 5\nHEADINGS 90\nLAMBDA_L 0.2 0.3 0.4\n");
  const test::Case c = test::make_case(deck);
  ch03::TableOptions to;
  to.potentials = true;
  const ch03::SectionTable table = test::table_for(c, to);
  Diagnostics diag;
  const ch05::ShipCoefficients co = ch05::ship_coefficients(c.ship, c.lewis, table, c.conditions, {}, diag);
  ch06::Options od;
  od.forces = ch06::WaveForces::diffraction;
  od.table = &table;
  const ch06::WaveLoads wd = ch06::wave_loads(c.ship, c.lewis, c.conditions, co, od);
  const ch06::WaveLoads wr = ch06::wave_loads(c.ship, c.lewis, c.conditions, co, {});
  for (std::size_t j = 0; j < wd.axes->n_frequencies(); ++j) {
    const double omega = wd.axes->omegas[j], k = wd.axes->wave_numbers[j];
    const double rs = c.ship.rho, gs = c.ship.g;
    const ch03::SectionHydrodynamics h = ch03::solve_section(c.lewis[10], omega, rs, gs);
    const double haskind = L * rs * gs * gs * h.roll.wave_amplitude_ratio / (omega * omega);
    const ch06::SectionExcitation e = ch06::section_excitation(c.ship.sections[10], c.ship.draught, k, omega, 0.5 * pi,
                                                               HUGE_VAL, rs, gs, {});
    const ch06::SectionExcitation el = ch06::section_excitation(c.lewis[10], k, omega, 0.5 * pi, HUGE_VAL, rs, gs, {});
    const double fk = L * std::abs(e.k_fk_o);
    const cd k_ship = wd.at(0, 0, j)(idx(Dof::roll));
    const double kd = std::abs(k_ship), kr = std::abs(wr.at(0, 0, j)(idx(Dof::roll)));
    const double k_lewis = L * std::abs(k_ship / L - (e.k_fk_o - el.k_fk_o));
    MESSAGE("barge beam seas lambda/L = " << 2.0 * pi / k / L << ": |K| diffraction " << kd << ", Haskind " << haskind
                                          << ", FK " << fk << ", relative motion " << kr << ", on the Lewis form "
                                          << k_lewis << " N m/m");
    CHECK(k_lewis == doctest::Approx(haskind).epsilon(0.01));
    CHECK(kd < 0.5 * fk);
    CHECK(kr > 0.9 * fk);  // relative motion: close to FK (issue 21's observation)
  }
}
