// ch07_motions/summary.cpp — the summary of the transfer functions printed at the head of the
// report (issue 18 item 8): the peak of each transfer function per speed and heading, and the
// uncoupled natural periods of heave, pitch and roll per speed [R815 ch.7.1].
#include <cmath>
#include <tuple>
#include <utility>

#include "ch07_motions/ch07_motions.hpp"
#include "core/constants.hpp"
#include "core/dof.hpp"

namespace seastrip::ch07 {

namespace {

/// a_ii + m_ii and c_ii at |omega_e| = w from the entries of one speed (increasing omega_e), linear
/// between them, the nearest end outside (c_ii carries speed terms of ch.5 that may depend on
/// omega_e); `inside` says whether w lies within the entries.
std::pair<double, double> inertia_restoring_at(const std::vector<ch05::EncounterCoefficients>& e, double m,
                                               Eigen::Index i, double w, bool& inside) {
  inside = w >= e.front().omega_e && w <= e.back().omega_e;
  if (w <= e.front().omega_e) return {m + e.front().A(i, i), e.front().C(i, i)};
  if (w >= e.back().omega_e) return {m + e.back().A(i, i), e.back().C(i, i)};
  std::size_t k = 1;
  while (e[k].omega_e < w) ++k;
  const double t = (w - e[k - 1].omega_e) / (e[k].omega_e - e[k - 1].omega_e);
  return {m + (1.0 - t) * e[k - 1].A(i, i) + t * e[k].A(i, i), (1.0 - t) * e[k - 1].C(i, i) + t * e[k].C(i, i)};
}

NaturalPeriod natural_period(const ch05::ShipCoefficients& c, std::size_t s, Eigen::Index i) {
  NaturalPeriod out;
  const auto& e = c.values[s];
  if (e.empty()) return out;
  const double m = c.mass(i, i);
  if (!(m > 0.0)) return out;
  // fixed point w = sqrt(c(w) / (m + a(w))): a and c change slowly with w, so it contracts; 200
  // iterations to 1e-12 relative are far more than needed
  bool inside = false;
  auto [inertia, restoring] = inertia_restoring_at(e, m, i, e[e.size() / 2].omega_e, inside);
  if (!(restoring > 0.0) || !(inertia > 0.0)) return out;
  double w = std::sqrt(restoring / inertia);
  for (int it = 0; it < 200; ++it) {
    std::tie(inertia, restoring) = inertia_restoring_at(e, m, i, w, inside);
    if (!(restoring > 0.0) || !(inertia > 0.0)) return out;  // no oscillation: no natural period
    const double next = std::sqrt(restoring / inertia);
    const bool done = std::abs(next - w) <= 1e-12 * w;
    w = next;
    if (done) break;
  }
  inertia_restoring_at(e, m, i, w, inside);
  out.period = 2.0 * pi / w;
  out.inside = inside;
  return out;
}

}  // namespace

MotionSummary summarise(const Rao& rao, const ch05::ShipCoefficients& coefficients, double lpp) {
  MotionSummary out;
  const std::size_t ns = rao.axes->n_speeds(), nh = rao.axes->n_headings(), nw = rao.axes->n_frequencies();
  out.peaks.assign(ns, std::vector<std::array<RaoPeak, 6>>(nh));
  for (std::size_t s = 0; s < ns; ++s)
    for (std::size_t h = 0; h < nh; ++h)
      for (Dof d : all_dofs) {
        RaoPeak& p = out.peaks[s][h][idx(d)];
        std::size_t best = nw;
        for (std::size_t w = 0; w < nw; ++w) {
          // rotations per wave slope k zeta_a, as the ch.7 tables of the report
          const double a = std::abs(rao.at(s, h, w)(idx(d))) / (is_rotation(d) ? rao.axes->wave_numbers[w] : 1.0);
          // round-off of a response that is zero by symmetry (roll in head seas) is not a peak:
          // 1e-12 of the table's own scale (1 m/m, 1 rad/rad), as report::printed_amplitude
          if (a > 1e-12 && a > p.amplitude) {
            p.amplitude = a;
            best = w;
          }
        }
        if (best == nw) continue;
        p.omega = rao.axes->omegas[best];
        p.omega_e = rao.axes->encounter_frequency(s, h, best);
        p.wave_length_ratio = 2.0 * pi / rao.axes->wave_numbers[best] / lpp;
        p.at_end = nw > 1 && (best == 0 || best == nw - 1);
      }
  for (std::size_t s = 0; s < coefficients.axes->n_speeds(); ++s) {
    out.heave.push_back(natural_period(coefficients, s, idx(Dof::heave)));
    out.pitch.push_back(natural_period(coefficients, s, idx(Dof::pitch)));
    out.roll.push_back(natural_period(coefficients, s, idx(Dof::roll)));
  }
  return out;
}

}  // namespace seastrip::ch07
