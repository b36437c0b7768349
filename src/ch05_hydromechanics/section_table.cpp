// ch05_hydromechanics/section_table.cpp — 2-D coefficients at the encounter frequency
// [R815 ch.3 values, used at omega_e as ch.5 requires].
//
// Interpolated method: per section, direct solves (ch03::solve_ship_section: Lewis multipoles or
// close-fit, per the SECTION_METHOD card) at nodes uniform
// in ln(omega) over the range needed, and a natural cubic spline in ln(omega) through each of the
// ten coefficients. ln(omega) is the natural variable: the heave added mass is ~ ln(omega) at low
// frequency, and the nodes are dense where the coefficients change fastest per octave.
#include <algorithm>
#include <array>
#include <cmath>

#include "core/parallel.hpp"
#include "ch03_potential_2d/ch03_potential_2d.hpp"
#include "ch03_potential_2d/surge.hpp"
#include "ch05_hydromechanics/ch05_hydromechanics.hpp"

namespace seastrip::ch05 {

namespace {

constexpr std::size_t n_quantities = 10;  // m22 n22 m33 n33 m44 n44 m24 n24 m42 n42

std::array<double, n_quantities> pack(const ch03::SectionHydrodynamics& h) {
  return {h.sway.added_mass,        h.sway.damping,        h.heave.added_mass,   h.heave.damping,
          h.roll.added_mass,        h.roll.damping,        h.roll_sway_added_mass, h.roll_sway_damping,
          h.sway_roll_added_mass,   h.sway_roll_damping};
}

void unpack(const std::array<double, n_quantities>& q, SectionValues& v) {
  v.m22 = q[0];
  v.n22 = q[1];
  v.m33 = q[2];
  v.n33 = q[3];
  v.m44 = q[4];
  v.n44 = q[5];
  v.m24 = q[6];
  v.n24 = q[7];
  v.m42 = q[8];
  v.n42 = q[9];
}

/// Second derivatives of the natural cubic spline through (t_i, f_i) (tridiagonal solve).
std::vector<double> spline_second(const std::vector<double>& t, const std::vector<double>& f) {
  const std::size_t n = t.size();
  std::vector<double> y2(n, 0.0), u(n, 0.0);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double sig = (t[i] - t[i - 1]) / (t[i + 1] - t[i - 1]);
    const double p = sig * y2[i - 1] + 2.0;
    y2[i] = (sig - 1.0) / p;
    const double d = (f[i + 1] - f[i]) / (t[i + 1] - t[i]) - (f[i] - f[i - 1]) / (t[i] - t[i - 1]);
    u[i] = (6.0 * d / (t[i + 1] - t[i - 1]) - sig * u[i - 1]) / p;
  }
  y2[n - 1] = 0.0;
  for (std::size_t k = n - 1; k-- > 0;) y2[k] = y2[k] * y2[k + 1] + u[k];
  y2[0] = 0.0;
  return y2;
}


}  // namespace

SectionTable::SectionTable(const ch02::Ship& ship, const std::vector<ch03::LewisForm>& forms,
                           double omega_lo, double omega_hi, const Options& options)
    : ship_(&ship), forms_(&forms), options_(options) {
  const std::size_t n_sec = forms.size();
  std::vector<double> x(n_sec), area(n_sec);
  for (std::size_t i = 0; i < n_sec; ++i) {
    x[i] = ship.sections[i].x;
    area[i] = ship.sections[i].area;
  }
  m11_ = ch03::surge_added_mass(x, area, ship.lpp, ship.breadth, ship.hydrostatics.volume, ship.rho);
  surge_weights_ = ch03::surge_distribution(x, area);
  if (options.method == EncounterMethod::direct) return;

  omega_hi = std::max(omega_hi, omega_lo);
  const double span = std::log(omega_hi / omega_lo);
  // At least 6 nodes; the range is widened by half a step each side so that every wanted
  // frequency lies well inside the table.
  const auto n_int = static_cast<std::size_t>(std::ceil(span * options.nodes_per_log_unit));
  const std::size_t n_nodes = std::max<std::size_t>(6, n_int + 1);
  const double step = std::max(span, 1e-3) / static_cast<double>(n_nodes - 1);
  const double t0 = std::log(omega_lo) - 0.5 * step;
  log_omega_.resize(n_nodes + 1);
  for (std::size_t j = 0; j <= n_nodes; ++j) log_omega_[j] = t0 + step * static_cast<double>(j);

  value_.assign(n_sec, std::vector<std::vector<double>>(n_quantities, std::vector<double>(log_omega_.size())));
  second_ = value_;
  // Independent per section (each writes only its own rows): parallel, deterministic.
  parallel_for(n_sec, options.threads, [&](std::size_t i) {
    if (forms[i].is_degenerate()) return;  // all zero
    for (std::size_t j = 0; j < log_omega_.size(); ++j) {
      const auto q = pack(ch03::solve_ship_section(ship.sections[i], forms[i], options.section_method,
                                                   std::exp(log_omega_[j]), ship.rho, ship.g));
      for (std::size_t c = 0; c < n_quantities; ++c) value_[i][c][j] = q[c];
    }
    for (std::size_t c = 0; c < n_quantities; ++c) second_[i][c] = spline_second(log_omega_, value_[i][c]);
  });
}

std::vector<SectionValues> SectionTable::at(double omega) const {
  const auto& forms = *forms_;
  const std::size_t n_sec = forms.size();
  std::vector<SectionValues> out(n_sec);
  // Surge [R815 ch.3.1]: Sargent-Kaplan M11' (frequency independent) with the Kaplan-Jacobs N11'
  // at omega, or the longitudinal Lewis section's M11, N11 at omega; both distributed by |dA/dx|.
  if (options_.surge == SurgeMethod::longitudinal_lewis) {
    const auto& h = ship_->hydrostatics;
    const ch03::SurgeTotals t = ch03::surge_longitudinal_lewis(ship_->lpp, ship_->breadth, ship_->draught, h.cb,
                                                               omega, ship_->rho, ship_->g);
    for (std::size_t i = 0; i < n_sec; ++i) {
      out[i].m11 = t.added_mass * surge_weights_[i];
      out[i].n11 = t.damping * surge_weights_[i];
    }
  } else {
    std::vector<double> x(n_sec), b(n_sec), d(n_sec), s(n_sec);
    for (std::size_t i = 0; i < n_sec; ++i) {
      const auto& sec = ship_->sections[i];
      x[i] = sec.x;
      b[i] = sec.breadth;
      d[i] = sec.draught;
      s[i] = sec.area_coefficient;
    }
    const std::vector<double> n11 = ch03::surge_damping(x, b, d, s, omega, ship_->rho, ship_->g);
    for (std::size_t i = 0; i < n_sec; ++i) {
      out[i].m11 = m11_[i];
      out[i].n11 = n11[i];
    }
  }

  if (options_.method == EncounterMethod::direct) {
    for (std::size_t i = 0; i < n_sec; ++i) {
      if (forms[i].is_degenerate()) continue;
      unpack(pack(ch03::solve_ship_section(ship_->sections[i], forms[i], options_.section_method, omega,
                                           ship_->rho, ship_->g)),
             out[i]);
    }
    return out;
  }
  const double t = std::clamp(std::log(omega), log_omega_.front(), log_omega_.back());
  const auto it = std::upper_bound(log_omega_.begin(), log_omega_.end(), t);
  std::size_t hi = static_cast<std::size_t>(it - log_omega_.begin());
  hi = std::clamp<std::size_t>(hi, 1, log_omega_.size() - 1);
  const std::size_t lo = hi - 1;
  const double h = log_omega_[hi] - log_omega_[lo];
  const double a = (log_omega_[hi] - t) / h, bb = (t - log_omega_[lo]) / h;
  for (std::size_t i = 0; i < n_sec; ++i) {
    if (forms[i].is_degenerate()) continue;
    std::array<double, n_quantities> q{};
    for (std::size_t c = 0; c < n_quantities; ++c) {
      const auto& f = value_[i][c];
      const auto& f2 = second_[i][c];
      q[c] = a * f[lo] + bb * f[hi] + ((a * a * a - a) * f2[lo] + (bb * bb * bb - bb) * f2[hi]) * h * h / 6.0;
    }
    unpack(q, out[i]);
  }
  return out;
}

}  // namespace seastrip::ch05
