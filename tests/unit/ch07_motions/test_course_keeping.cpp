// Guards issue 26 item 2: sway and yaw as omega_e -> 0 at speed in following and quartering seas.
// The barge of decks/barge at 15.7 m/s (Fn 0.50), mu = 30 deg: omega_e = omega - k V cos(mu) passes 0
// at omega0 = g / (V cos mu) = 0.7215 rad/s, where surge, sway and yaw have no restoring.
//  * COURSE_KEEPING (yaw autopilot C_R, B_R): the yaw at omega_e -> 0 is the static balance
//    psi = N_w / C_R of the wave yaw moment against the autopilot stiffness.
//  * The band |omega_e| < ch07::low_encounter_limit is flagged not physical (rao.csv, report) and
//    its wave energy, left out of the ch.11 statistics, is printed per sea state.
// Tolerances are stated at each check.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "ch07_motions/ch07_motions.hpp"
#include "core/constants.hpp"
#include "core/dof.hpp"
#include "deck/parse.hpp"
#include "pipeline.hpp"
#include "report/report.hpp"

using namespace seastrip;

namespace {

/// decks/barge without its speed, heading, frequency, output and point cards, plus `extra`.
std::string barge(const std::string& extra) {
  std::ifstream in(std::string(SEASTRIP_SOURCE_DIR) + "/decks/barge/barge.dat");
  std::string line, out;
  while (std::getline(in, line)) {
    bool drop = false;
    for (const char* k : {"SPEEDS", "HEADINGS", "OMEGA", "OUTPUT", "POINT"}) drop = drop || line.rfind(k, 0) == 0;
    if (!drop) out += line + "\n";
  }
  return out + extra;
}

Results run_text(const std::string& text) {
  Diagnostics diag;
  const deck::Deck d = deck::read_deck_from_text("test.dat", text, diag);
  if (diag.n_errors() > 0) throw std::runtime_error(diag.render());
  return run_case(d, diag);
}

// 15.7 m/s, mu = 30 deg; omega0 = 9.81 / (15.7 cos 30) = 0.72149 rad/s (omega_e = 4e-6 rad/s there).
const std::string quartering =
    "SPEEDS MS 15.7\nHEADINGS 30\nOMEGA 0.2 0.3 0.4 0.5 0.6 0.7 0.7215 0.75 0.8 0.9 1.0 1.2 1.4 1.6 1.8 2.0\n";
constexpr std::size_t w0 = 6;  // omega = 0.7215

// Rigid yaw inertia I_zz = rho nabla k_zz^2 = 1025 * 10000 * 25^2 = 6.406e9 kg m^2; the autopilot
// C_R = I_zz (2 pi / 20 s)^2 = 6.32e8 N m/rad (yaw period 20 s), B_R = 2 * 0.7 sqrt(I_zz C_R) = 2.81e9.
const std::string autopilot = "COURSE_KEEPING 6.32e8 2.81e9\n";

}  // namespace

TEST_CASE("ch07: COURSE_KEEPING: yaw at omega_e -> 0 is the static balance N_w / C_R (guards issue 26 item 2)") {
  const Results free = run_text(barge(quartering));
  const Results kept = run_text(barge(quartering + autopilot));
  const int i2 = idx(Dof::sway), i6 = idx(Dof::yaw);
  REQUIRE(std::abs(kept.rao.axes->encounter_frequency(0, 0, w0)) < 1e-4);
  const double C_R = 6.32e8, B_R = 2.81e9;
  CHECK(kept.rao.course_keeping.stiffness == C_R);
  const std::complex<double> N_w = kept.wave_loads.force[kept.wave_loads.axes->flat(0, 0, w0)](i6);
  const std::complex<double> psi = kept.rao.at(0, 0, w0)(i6);
  const std::complex<double> psi_static = N_w / C_R;
  // The yaw row at the solved omega_e (the ch.5 floor w_f = 0.05 sqrt(g/L) = 0.0157 rad/s):
  // (C_R + delta) psi + coupling = N_w with delta = -w_f^2 (I_zz + a66) + i w_f (b66 + B_R); the
  // symmetric barge has no yaw-row coupling to sway or roll at this heading (a62 = b62 = c62 = 0, see
  // coefficients.csv). So |psi / psi_static - 1| = |delta| / |C_R + delta| <= d / (C_R - d), d = |delta|.
  const auto& co = kept.coefficients.at(0, 0, w0);
  const double wf = kept.coefficients.omega_e_floor;
  const double izz = kept.ship.loading.mass_matrix(i6, i6);
  const double d = std::hypot(wf * wf * (izz + co.A(i6, i6)), wf * (co.B(i6, i6) + B_R));
  REQUIRE(d < 0.5 * C_R);
  CHECK(std::abs(psi / psi_static - 1.0) <= d / (C_R - d));
  CHECK(std::abs(psi / psi_static - 1.0) < 0.1);  // the dynamic terms are a small correction (d/C_R = 7 %)
  MESSAGE(fmt::format("yaw at omega_e -> 0: {:.4f} rad/m, static balance {:.4f} rad/m; without course keeping {:.4f}",
                      std::abs(psi), std::abs(psi_static), std::abs(free.rao.at(0, 0, w0)(i6))));
  // Without course keeping the yaw there is a free inertia under the same moment: |psi| =
  // |N_w| / |delta| is set by the floor, ~ C_R / d = 14 times the course-kept value, and flagged.
  CHECK(std::abs(free.rao.at(0, 0, w0)(i6)) > 5.0 * std::abs(psi));
  CHECK_FALSE(free.rao.physical(i6, 0, 0, w0));
  CHECK(kept.rao.physical(i6, 0, 0, w0));
  // Sway has no restoring with or without course keeping: flagged in the band, physical outside.
  CHECK_FALSE(kept.rao.physical(i2, 0, 0, w0));
  CHECK_FALSE(free.rao.physical(i2, 0, 0, w0));
  CHECK(kept.rao.physical(i2, 0, 0, 0));  // omega = 0.2: omega_e = 0.145 rad/s > 0.105
  CHECK(kept.rao.physical(idx(Dof::heave), 0, 0, w0));
  // Sway in the band: no physical bound in strip theory (a free mass under a steady side force
  // drifts away; strip theory has no manoeuvring lift Y_v). The printed number is bounded by the
  // ch.5 floor: the free-mass response |F_2 - i w_f b26 psi| / (w_f^2 (m + a22)) (+ 1e-6 rounding).
  for (const Results* r : {&free, &kept}) {
    const auto& c = r->coefficients.at(0, 0, w0);
    const double m = r->ship.loading.mass_matrix(i2, i2);
    const std::complex<double> F2 = r->wave_loads.force[r->wave_loads.axes->flat(0, 0, w0)](i2);
    const std::complex<double> p = r->rao.at(0, 0, w0)(i6);
    const double bound = (std::abs(F2) + wf * std::abs(c.B(i2, i6)) * std::abs(p) +
                          wf * wf * std::abs(c.A(i2, i6)) * std::abs(p)) /
                         (wf * wf * (m + c.A(i2, i2)) - wf * std::abs(c.B(i2, i2)));
    CHECK(std::abs(r->rao.at(0, 0, w0)(i2)) <= bound * (1.0 + 1e-6));
    CHECK(std::isfinite(std::abs(r->rao.at(0, 0, w0)(i2))));
  }
}

TEST_CASE("ch07: case_equations assembles the one system ch.7, ch.11's re-solve and ch.8 use") {
  // (guards issue 19 item 2 and issue 26 item 2: the equations were assembled in three places,
  // motions.cpp, irregular.cpp and structural_loads.cpp, kept in step by a test of their outputs)
  // The one assembly is checked term by term against its definition [R815 ch.2.5, ch.4, ch.7.1]:
  // A = ch.5's, C = ch.5's + C_R at (yaw, yaw), B = ch.5's + B_R at (yaw, yaw) + ch.4's surge terms
  // b11, b15 = b51, b55 + b44_visc(|omega_e|, phi_a); omega_e floored with its sign; and its solve
  // satisfies K s = F to round-off (1e-9 of |F|: K is equilibrated, condition ~1e4 here).
  const Results r = run_text(barge(quartering + autopilot + "OUTPUT loads\n"));
  ch07::MotionOptions o;
  o.viscous = &r.viscous;
  o.course_keeping = r.rao.course_keeping;
  REQUIRE(o.course_keeping.applies(r.rao.axes->speeds_ms[0]));
  const int i1 = idx(Dof::surge), i4 = idx(Dof::roll), i5 = idx(Dof::pitch), i6 = idx(Dof::yaw);
  const double floor = r.coefficients.omega_e_floor;
  for (std::size_t w = 0; w < r.rao.axes->n_frequencies(); ++w) {
    CAPTURE(w);
    const double we = r.rao.axes->encounter_frequency(0, 0, w), phi = deg_to_rad(7.0);
    const ch07::CaseEquations eq = ch07::case_equations(r.ship, r.coefficients, o, 0, 0, w, we, phi);
    const ch05::EncounterCoefficients& c5 = r.coefficients.at(0, 0, w);
    CHECK(eq.omega_e == (std::abs(we) < floor ? std::copysign(floor, we) : we));
    CHECK(eq.coefficients.A == c5.A);
    ch05::Matrix6d C = c5.C, B = c5.B;
    C(i6, i6) += o.course_keeping.stiffness;
    B(i6, i6) += o.course_keeping.damping;
    const ch04::SurgeDamping& sd = r.viscous.surge[0];
    B(i1, i1) += sd.n11;
    B(i1, i5) += sd.n15;
    B(i5, i1) += sd.n15;
    B(i5, i5) += sd.n55;
    const double b44 = ch04::viscous_roll_damping(r.viscous, r.rao.axes->speeds_ms[0], std::abs(eq.omega_e), phi);
    CHECK(b44 > 0.0);
    B(i4, i4) += b44;
    CHECK(eq.coefficients.C == C);
    CHECK((eq.coefficients.B - B).cwiseAbs().maxCoeff() <= 1e-12 * B.cwiseAbs().maxCoeff());
    CHECK(eq.viscous(i4, i4) == b44);
    CHECK(eq.viscous(i5, i1) == sd.n15);
    CHECK(eq.roll_amplitude == phi);
    // its solve: K s = F
    const ch07::Vector6cd F = r.wave_loads.force[r.wave_loads.axes->flat(0, 0, w)];
    const ch07::Vector6cd s = ch07::solve_case(r.ship, r.coefficients, eq, F, {"test"});
    const double wq = eq.omega_e;
    ch07::Vector6cd Ks = ch07::Vector6cd::Zero();
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j)
        Ks(i) += std::complex<double>(-wq * wq * (r.coefficients.mass(i, j) + eq.coefficients.A(i, j)) +
                                          eq.coefficients.C(i, j),
                                      wq * eq.coefficients.B(i, j)) *
                 s(j);
    CHECK((Ks - F).cwiseAbs().maxCoeff() <= 1e-9 * F.cwiseAbs().maxCoeff());
    // ch.7's motions are this solve at the amplitude they were linearised at (exactly: one code path)
    const double used = r.rao.roll_amplitude[r.rao.axes->flat(0, 0, w)];
    const ch07::Vector6cd m = ch07::solve_case(r.ship, r.coefficients,
                                               ch07::case_equations(r.ship, r.coefficients, o, 0, 0, w, we, used), F,
                                               {"test"});
    CHECK((m - r.rao.at(0, 0, w)).cwiseAbs().maxCoeff() == 0.0);
  }
  // ch.8 applies the same system: with the rudder couple in the lateral bending the loads still
  // close at the bow to round-off (1e-10 of rho g nabla L, as tests/unit/ch08_structural_loads).
  REQUIRE_FALSE(r.structural_loads.empty());
  CHECK(r.structural_loads.max_closure_force() < 1e-10);
  CHECK(r.structural_loads.max_closure_moment() < 1e-10);
}

TEST_CASE("ch07: the low-encounter band is marked in the report and rao.csv (guards issue 26 item 2)") {
  const Results free = run_text(barge(quartering));
  const Results kept = run_text(barge(quartering + autopilot));
  const std::string rep_free = report::ch07_part(free), rep_kept = report::ch07_part(kept);
  CHECK(rep_free.find("NOT PHYSICAL: SURGE SWAY YAW") != std::string::npos);
  CHECK(rep_kept.find("NOT PHYSICAL: SURGE SWAY\n") != std::string::npos);
  CHECK(rep_kept.find("NOT PHYSICAL: SURGE SWAY YAW") == std::string::npos);
  const std::string csv = report::rao_csv(free);
  CHECK(
      csv.rfind(
          "speed_ms,froude,heading_deg,omega,omega_e,wave_length,dof,amplitude,amplitude_unit,phase_deg,amplitude_deg,physical\n",
          0) == 0);
  // Rows at omega = 0.7215: sway and yaw flagged 0, heave 1; at omega = 0.2 all 1.
  std::istringstream in(csv);
  std::string line;
  int flagged = 0, rows_w0 = 0;
  while (std::getline(in, line)) {
    if (line.find(",0.7215,") == std::string::npos) continue;
    ++rows_w0;
    const bool no_restoring = line.find(",surge,") != std::string::npos || line.find(",sway,") != std::string::npos ||
                              line.find(",yaw,") != std::string::npos;
    CHECK(line.back() == (no_restoring ? '0' : '1'));
    flagged += no_restoring ? 1 : 0;
  }
  CHECK(rows_w0 == 6);
  CHECK(flagged == 3);
}

TEST_CASE(
    "ch11: a following-sea case states the wave energy left out, = the spectrum over the band "
    "(guards issue 26 item 2)") {
  // Bretschneider H1/3 = 3.35 m, Tp = 9 s: S = (B H^2/4) w^-5 exp(-B/w^4), B = 1.25 (2 pi/Tp)^4, whose
  // integral is known in closed form: int_a^b S dw / m0 = exp(-B/b^4) - exp(-B/a^4) (m0 = H^2/16).
  const std::string grid = "SPEEDS MS 15.7\nHEADINGS 30\nOMEGA_RANGE 0.2 2.0 0.02\n";
  const Results r = run_text(barge(grid + "SPECTRUM s BRETSCHNEIDER 3.35 TP 9\n"));
  const ch11::StatisticsEntry* sway = nullptr;
  for (const auto& e : r.statistics.responses)
    if (e.response == "sway") sway = &e;
  REQUIRE(sway != nullptr);
  REQUIRE(sway->stats.low_encounter_excluded);
  // Band |omega_e| < L (deep water, omega_e = w - a w^2, a = V cos mu / g): from the root of
  // a w^2 - w + L = 0 above 1/(2a) to the root of a w^2 - w - L = 0 (the one below 1/(2a) is
  // L (1 + O(a L)) = 0.105 rad/s, under the grid's 0.2 rad/s).
  const double L = r.rao.band_limit, a = 15.7 * std::cos(deg_to_rad(30.0)) / 9.81;
  const double wb = (1.0 + std::sqrt(1.0 - 4.0 * a * L)) / (2.0 * a),
               wc = (1.0 + std::sqrt(1.0 + 4.0 * a * L)) / (2.0 * a);
  const double B = 1.25 * std::pow(2.0 * pi / 9.0, 4.0);
  const double exact = std::exp(-B / std::pow(wc, 4.0)) - std::exp(-B / std::pow(wb, 4.0));
  // The statistics leave out whole fine-grid nodes (2001 points on 0.2-2.0 rad/s, dw = 9e-4): the
  // trapezoid over the masked nodes differs from the exact band by at most one interval dw at each
  // edge, 2 dw S_max / m0, plus the trapezoid error (S'' dw^2, negligible).
  const double dw = 1.8 / (ch11::n_fine - 1), m0 = 3.35 * 3.35 / 16.0;
  const double s_max = r.spectra[0].at(r.spectra[0].omega_peak);
  const double tol = 2.0 * dw * s_max / m0;
  MESSAGE(fmt::format("omitted {:.5f} of the wave m0, exact band {:.5f} (tolerance {:.1e}); band {:.4f}-{:.4f} rad/s",
                      sway->stats.band_wave_fraction, exact, tol, wb, wc));
  CHECK(exact > 0.1);  // the sea's peak (0.70 rad/s) lies in the band: a real test
  CHECK(std::abs(sway->stats.band_wave_fraction - exact) <= tol);
  // Printed per sea state in the statistics.
  const std::string rep = report::ch11_part(r);
  CHECK(rep.find("WAVE ENERGY LEFT OUT") != std::string::npos);
  CHECK(rep.find(fmt::format("{:.5f}", sway->stats.band_wave_fraction)) != std::string::npos);
}

TEST_CASE("ch07/ch11: TRACK_KEEPING bounds sway at omega_e -> 0, without it sway is flagged near-steady (issue 26)") {
  // Guards issue 26 (sway has no restoring even with COURSE_KEEPING): the barge at 15.7 m/s,
  // mu = 30 deg, Bretschneider H1/3 = 3.35 m, Tp = 9 s. Without track keeping the band is left
  // out, but just outside it |H| ~ F/(omega_e^2 M) and the significant sway (57 m before this
  // change) comes mostly from |omega_e| < 3 x the band limit: the statistic is flagged
  // "near_steady" in statistics.csv and the report. With TRACK_KEEPING C_Y B_Y the sway at
  // omega_e -> 0 is the static balance Y_w / C_Y (same bound as the yaw check above) and the
  // significant sway is bounded by it.
  // Track keeper: rigid sway mass m = 1.025e7 kg, closed-loop sway period 30 s (slower than the
  // 20 s heading loop): C_Y = m (2 pi/30)^2 = 4.496e5 N/m, damping ratio 0.7: B_Y = 1.4 sqrt(m C_Y) = 3.006e6 N s/m.
  const std::string sea = "SPECTRUM s BRETSCHNEIDER 3.35 TP 9\n";
  const std::string track = "TRACK_KEEPING 4.496e5 3.006e6\n";
  const Results free = run_text(barge(quartering + autopilot + sea));
  const Results kept = run_text(barge(quartering + autopilot + track + sea));
  const int i2 = idx(Dof::sway);
  auto sway_stats = [](const Results& r) -> const ch11::StatisticsEntry& {
    return r.statistics.at(0, 0, 0, ch11::ResponseKey::of_motion(Dof::sway));
  };
  // Without track keeping: flagged, in statistics.csv and in the report.
  const ch11::StatisticsEntry& f = sway_stats(free);
  MESSAGE(fmt::format("sway without track keeping: r1/3 = {:.2f} m, near-steady share {:.3f}",
                      f.stats.significant_amplitude, f.stats.near_steady_fraction));
  CHECK(f.stats.low_encounter_excluded);
  CHECK(f.stats.near_steady_fraction > ch11::near_steady_share);
  CHECK(f.stats.near_steady);
  CHECK(report::statistics_csv(free).find(",sway,") != std::string::npos);
  {
    std::istringstream in(report::statistics_csv(free));
    std::string line;
    bool found = false;
    while (std::getline(in, line))
      if (line.find(",sway,") != std::string::npos) found = line.ends_with(",near_steady");
    CHECK(found);
  }
  CHECK(report::ch11_part(free).find("DOMINATED BY NEAR-STEADY ENCOUNTER") != std::string::npos);
  // Heave has restoring and is never checked.
  CHECK(free.statistics.at(0, 0, 0, ch11::ResponseKey::of_motion(Dof::heave)).stats.near_steady_fraction < 0.0);
  // With track keeping: sway has restoring, physical in the band, and at omega_e -> 0 it is the
  // static balance of the sway row, y = (Y_w - sum_j K_2j s_j) / K_22 with K_22 = C_Y + delta,
  // delta = -w_f^2 (m + a22) + i w_f (b22 + B_Y) at the floor w_f: so |y| <= (|Y_w| + sum_j |K_2j| |s_j|) / (C_Y - |delta|)
  // (j: roll and yaw, the barge's sway couplings), a bound independent of the floor as long as
  // |delta| << C_Y; without track keeping the same row has C_Y = 0 and |y| ~ |Y_w| / |delta|.
  REQUIRE(kept.rao.course_keeping.track_applies(15.7));
  CHECK(kept.rao.physical(i2, 0, 0, w0));
  const double C_Y = 4.496e5, B_Y = 3.006e6;
  const auto& co = kept.coefficients.at(0, 0, w0);
  const double wf = kept.coefficients.omega_e_floor;
  const double m = kept.ship.loading.mass_matrix(i2, i2);
  const double d = std::hypot(wf * wf * (m + co.A(i2, i2)), wf * (co.B(i2, i2) + B_Y));
  REQUIRE(d < 0.5 * C_Y);
  const std::complex<double> Y_w = kept.wave_loads.force[kept.wave_loads.axes->flat(0, 0, w0)](i2);
  const ch07::Vector6cd s = kept.rao.at(0, 0, w0);
  double coupling = 0.0;
  for (int j : {idx(Dof::roll), idx(Dof::yaw)})
    coupling += std::abs(std::complex<double>(co.C(i2, j) - wf * wf * co.A(i2, j), wf * co.B(i2, j))) * std::abs(s(j));
  const double y_bound = (std::abs(Y_w) + coupling) / (C_Y - d);
  MESSAGE(fmt::format("sway at omega_e -> 0 with track keeping: {:.3f} m/m (bound {:.3f}, Y_w/C_Y {:.3f}); free: {:.1f}",
                      std::abs(s(i2)), y_bound, std::abs(Y_w / C_Y), std::abs(free.rao.at(0, 0, w0)(i2))));
  CHECK(std::abs(s(i2)) <= y_bound * (1.0 + 1e-9));
  CHECK(std::abs(s(i2)) < 0.05 * std::abs(free.rao.at(0, 0, w0)(i2)));
  // The significant sway is bounded by the static balance of the largest wave side force over the
  // sea: r1/3 <= 2 sqrt(int (|Y_w|/|K_22|)^2 S) with |K_22| >= C_Y - omega_e^2 (m + a22) ... here simply
  // by 2 sqrt(m0_wave) max_w |y(w)|: the RAO is bounded everywhere, and so is the statistic.
  const ch11::StatisticsEntry& k = sway_stats(kept);
  double y_max = 0.0;
  for (std::size_t w = 0; w < kept.rao.axes->n_frequencies(); ++w)
    y_max = std::max(y_max, std::abs(kept.rao.at(0, 0, w)(i2)));
  const double bound = 2.0 * std::sqrt(kept.spectra[0].moments.m0) * y_max;
  MESSAGE(fmt::format("sway with track keeping: r1/3 = {:.2f} m (bound {:.2f} m), near-steady share {:.3f}",
                      k.stats.significant_amplitude, bound, k.stats.near_steady_fraction));
  CHECK_FALSE(k.stats.low_encounter_excluded);
  CHECK(std::isfinite(k.stats.significant_amplitude));
  CHECK(k.stats.significant_amplitude <= bound * 1.05);  // 5 %: the RAO's peak may lie between the deck's points
  // ch.8 still closes at the bow with the track-keeping side force at G (1e-10, as above).
  const Results loads = run_text(barge(quartering + autopilot + track + "OUTPUT loads\n"));
  CHECK(loads.structural_loads.max_closure_force() < 1e-10);
  CHECK(loads.structural_loads.max_closure_moment() < 1e-10);
}
