// ch03_potential_2d/detail_wave_function.cpp — w_Bs^h = e^{-u} F(u), F(u) = gamma_E + ln u +
// sum_{n>=1} u^n/(n n!), u = -iKz.  R815 ch.3.2 (Porter 1960 series instead of Ursell's integrals).
//
// Two convergent methods:
//  * Porter's power series (Porter 1960) for small |u|, and near the Stokes line arg u = 0 (deep
//    points right under the section) where e^{-u} F(u) has no cancellation: its terms peak at
//    about e^{|u|}/sqrt(2 pi |u|) while the result is of order e^{Re u}/|u|, so the series loses
//    about (|u| - Re u)/ln 10 decimal digits.
//  * Otherwise the exponential integral: F(u) = -E1(-u) - i pi (principal E1; the -i pi makes
//    arg u = -pi/2 ... 0 continuous with the series), so that
//        e^{-u} F(u) = -[e^{v} E1(v)]_{v=-u} - i pi e^{-u},
//    with e^{v} E1(v) from its even (Jacobi) continued fraction
//        e^{v} E1(v) = 1/(v + 1 - 1^2/(v + 3 - 2^2/(v + 5 - ...))),
//    evaluated by the modified Lentz method.  It converges in the cut plane, fast for large |v|
//    and away from the negative real axis (arg v = pi, i.e. arg u = 0), which is where the power
//    series takes over.
// Switch rule (measured against 50-digit evaluations, see the manual): series if |u| <= 8, or if
// |u| - Re u <= 4 and |u| <= 45 (at most e^4, i.e. 1.7 digits, lost); else continued fraction
// (at most ~50 terms in its region).
#include "ch03_potential_2d/detail_wave_function.hpp"

#include <array>
#include <cmath>
#include <vector>

#include "core/constants.hpp"

namespace seastrip::ch03::detail {

namespace {

constexpr int max_series_terms = 200;
constexpr int max_fraction_terms = 400;

// 1/n for the series, n = 0 .. max_series_terms (entry 0 unused).
constexpr std::array<double, max_series_terms + 1> make_inverse() {
  std::array<double, max_series_terms + 1> t{};
  for (int n = 1; n <= max_series_terms; ++n) t[static_cast<std::size_t>(n)] = 1.0 / n;
  return t;
}
constexpr std::array<double, max_series_terms + 1> inverse = make_inverse();

inline Cx mul(Cx a, Cx b) { return {a.re * b.re - a.im * b.im, a.re * b.im + a.im * b.re}; }
inline Cx div(Cx a, Cx b) {
  // Smith's algorithm: no overflow for large |b|.
  if (std::fabs(b.re) >= std::fabs(b.im)) {
    const double r = b.im / b.re, d = b.re + b.im * r;
    return {(a.re + a.im * r) / d, (a.im - a.re * r) / d};
  }
  const double r = b.re / b.im, d = b.re * r + b.im;
  return {(a.re * r + a.im) / d, (a.im * r - a.re) / d};
}

// e^{-u}
inline Cx exp_minus(double u_re, double u_im) {
  const double e = std::exp(-u_re);
  return {e * std::cos(u_im), -e * std::sin(u_im)};
}

// R815 ch.3.2; Porter (1960): F(u) = gamma_E + ln u + sum u^n/(n n!), times e^{-u}.
SourceWave by_series(double u_re, double u_im) {
  const double abs_u = std::hypot(u_re, u_im);
  Cx t{1.0, 0.0};    // u^n/n!
  Cx sum{0.0, 0.0};  // sum_{n>=1} u^n/(n n!)
  for (int n = 1; n <= max_series_terms; ++n) {
    const double inv_n = inverse[static_cast<std::size_t>(n)];
    t = Cx{(t.re * u_re - t.im * u_im) * inv_n, (t.re * u_im + t.im * u_re) * inv_n};
    sum.re += t.re * inv_n;
    sum.im += t.im * inv_n;
    if (n > abs_u) {
      const double tt = (t.re * t.re + t.im * t.im) * inv_n * inv_n;
      const double ss = sum.re * sum.re + sum.im * sum.im + 1.0;
      if (tt < 1e-36 * ss) break;
    }
  }
  const Cx f{euler_gamma + std::log(abs_u) + sum.re, std::atan2(u_im, u_re) + sum.im};
  const Cx e = exp_minus(u_re, u_im);
  return {mul(e, f), e};
}

// e^{v} E1(v) by the even continued fraction, modified Lentz method:
//   D = b0 + a1/(b1 + a2/(b2 + ...)),  b0 = v + 1,  a_k = -k^2,  b_k = v + 2k + 1;  e^v E1(v) = 1/D.
Cx exp_e1(Cx v) {
  constexpr double tiny = 1e-300;
  constexpr double eps = 1e-16;
  auto nonzero = [](Cx z) { return (z.re == 0.0 && z.im == 0.0) ? Cx{tiny, 0.0} : z; };
  Cx f = nonzero(Cx{v.re + 1.0, v.im});
  Cx c = f;
  Cx d{0.0, 0.0};
  for (int k = 1; k <= max_fraction_terms; ++k) {
    const double a = -static_cast<double>(k) * static_cast<double>(k);
    const Cx b{v.re + 2.0 * k + 1.0, v.im};
    d = div(Cx{1.0, 0.0}, nonzero(Cx{b.re + a * d.re, b.im + a * d.im}));
    const Cx ac = div(Cx{a, 0.0}, c);
    c = nonzero(Cx{b.re + ac.re, b.im + ac.im});
    const Cx delta = mul(c, d);
    f = mul(f, delta);
    if (std::fabs(delta.re - 1.0) + std::fabs(delta.im) < eps) break;
  }
  return div(Cx{1.0, 0.0}, f);
}

}  // namespace

SourceWaveMethod source_wave_method(double u_re, double u_im) {
  const double abs_u = std::hypot(u_re, u_im);
  if (abs_u <= 8.0 || (abs_u - u_re <= 4.0 && abs_u <= 45.0)) return SourceWaveMethod::porter_series;
  return SourceWaveMethod::continued_fraction;
}

SourceWave source_wave(double u_re, double u_im) { return source_wave(u_re, u_im, source_wave_method(u_re, u_im)); }

SourceWave source_wave(double u_re, double u_im, SourceWaveMethod method) {
  if (method == SourceWaveMethod::porter_series) return by_series(u_re, u_im);
  const Cx g = exp_e1(Cx{-u_re, -u_im});
  const Cx e = exp_minus(u_re, u_im);
  // e^{-u} F(u) = -e^{v} E1(v) - i pi e^{-u}
  return {Cx{-g.re + pi * e.im, -g.im - pi * e.re}, e};
}


// Fast evaluation (issue 23): a table of Taylor polynomials in the complex u plane, the approach
// of the panel codes' free-surface Green-function tables (Newman 1985, "Algorithms for the
// free-surface Green function", J. Eng. Math. 19, tabulates the 3-D wave term by polynomial
// approximations in sub-domains of the non-dimensional coordinates); here the 2-D term is
// analytic in u away from u = 0 and the negative real axis, so its Taylor series about a point c
// follows exactly from w' = -w + 1/u (which follows from F'(u) = e^u/u):
//     a_0 = w(c),   a_{n+1} = (-a_n + (-1)^n c^{-(n+1)})/(n + 1).
// The recurrence is forward-stable (its homogeneous part (-1)^n/n! decays).  The error of the
// degree-D polynomial on a cell of half-diagonal d is that of the 1/u part, about
// (d/|c|)^{D+1}/(|c| - d); with d = 0.177, |c| >= 1.8 and D = 12 it is below 5e-14, against
// |w| >= 0.04 in the table's region (|w| ~ 1/|u| for large |u|), i.e. < 1e-12 relative; the centre
// values come from source_wave() (accurate to ~1e-14, see above).  Test: "fast source wave".
namespace {

constexpr double fast_cell = 0.25;
constexpr int fast_cells = 96;  // per axis: 0 .. 24
constexpr int fast_degree = 12;
constexpr double fast_r_min = 2.0;  // below: Porter series (cheap there, and 1/u is not smooth)

struct FastTable {
  std::vector<Cx> coef;  // [(i * fast_cells + j) * (fast_degree + 1) + n]
  FastTable() : coef(static_cast<std::size_t>(fast_cells * fast_cells * (fast_degree + 1))) {
    for (int i = 0; i < fast_cells; ++i) {
      for (int j = 0; j < fast_cells; ++j) {
        const Cx c{(i + 0.5) * fast_cell, -(j + 0.5) * fast_cell};
        Cx* a = &coef[static_cast<std::size_t>((i * fast_cells + j) * (fast_degree + 1))];
        a[0] = source_wave(c.re, c.im).w_bs;
        const Cx inv_c = div(Cx{1.0, 0.0}, c);
        Cx p = inv_c;  // (-1)^n c^{-(n+1)}
        for (int n = 0; n < fast_degree; ++n) {
          a[n + 1] = Cx{(p.re - a[n].re) / (n + 1), (p.im - a[n].im) / (n + 1)};
          p = mul(p, Cx{-inv_c.re, -inv_c.im});
        }
      }
    }
  }
};

const FastTable& fast_table() {
  static const FastTable table;
  return table;
}

}  // namespace

SourceWave source_wave_fast(double u_re, double u_im) {
  const double v = -u_im;
  if (u_re * u_re + v * v < fast_r_min * fast_r_min || !(u_re < fast_cells * fast_cell) ||
      !(v < fast_cells * fast_cell)) {
    return source_wave(u_re, u_im);
  }
  const int i = static_cast<int>(u_re / fast_cell), j = static_cast<int>(v / fast_cell);
  const Cx* a = &fast_table().coef[static_cast<std::size_t>((i * fast_cells + j) * (fast_degree + 1))];
  const Cx d{u_re - (i + 0.5) * fast_cell, u_im + (j + 0.5) * fast_cell};
  Cx s = a[fast_degree];
  for (int n = fast_degree - 1; n >= 0; --n) {
    s = Cx{s.re * d.re - s.im * d.im + a[n].re, s.re * d.im + s.im * d.re + a[n].im};
  }
  return {s, exp_minus(u_re, u_im)};
}

}  // namespace seastrip::ch03::detail
