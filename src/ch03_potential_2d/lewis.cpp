// ch03_potential_2d/lewis.cpp — Lewis coefficients of a section. [R815 ch.3 intro; Lewis 1929]
#include "ch03_potential_2d/lewis.hpp"

#include <algorithm>
#include <cmath>

#include "core/constants.hpp"

namespace seastrip::ch03 {

std::string_view name(LewisKind k) {
  switch (k) {
    case LewisKind::conventional: return "conventional";
    case LewisKind::bulbous: return "bulbous";
    case LewisKind::tunnelled: return "tunnelled";
    case LewisKind::bulbous_tunnelled: return "bulbous+tunnelled";
    case LewisKind::degenerate: return "degenerate";
  }
  return "?";
}

std::string_view name(LewisClip c) {
  switch (c) {
    case LewisClip::none: return "none";
    case LewisClip::re_entrant: return "re-entrant";
    case LewisClip::looped: return "looped";
    case LewisClip::thin: return "thin";
    case LewisClip::flat: return "flat";
  }
  return "?";
}

SigmaBounds sigma_bounds(double h0) {
  const double c = 3.0 * pi / 32.0;
  SigmaBounds b{};
  b.re_entrant = h0 <= 1.0 ? c * (2.0 - h0) : c * (2.0 - 1.0 / h0);
  b.bulbous = c * (3.0 + h0 / 4.0);
  b.tunnelled = c * (3.0 + 1.0 / (4.0 * h0));
  b.looped = (pi / 32.0) * (10.0 + h0 + 1.0 / h0);
  return b;
}

namespace {

// Relative margin kept inside a bound when clipping: at the looped bound the mapping derivative
// vanishes on the contour, and at the re-entrant bound the contour has a cusp.
constexpr double bound_margin = 1e-6;

}  // namespace

LewisForm lewis_form(double breadth, double draught, double area) {
  LewisForm f;
  f.breadth = breadth;
  f.draught = draught;
  if (!(breadth > 0.0) || !(draught > 0.0) || !(area > 0.0)) {
    f.kind = LewisKind::degenerate;
    return f;
  }
  f.sigma_input = area / (breadth * draught);

  // Guards against very thin and very flat sections [R815 ch.3]: B_s/2 >= 0.01 D_s, D_s >= 0.01 B_s/2.
  // The area coefficient is kept, so the guarded section has the same fullness.
  double half_b = 0.5 * breadth;
  double d = draught;
  if (half_b < 0.01 * d) {
    half_b = 0.01 * d;
    f.clip = LewisClip::thin;
  } else if (d < 0.01 * half_b) {
    d = 0.01 * half_b;
    f.clip = LewisClip::flat;
  }
  f.breadth = 2.0 * half_b;
  f.draught = d;
  const double h0 = half_b / d;  // called H_0 in [R815 ch.3]
  double sigma = f.sigma_input;  // called sigma_s in [R815 ch.3]

  const SigmaBounds b = sigma_bounds(h0);
  if (sigma <= b.re_entrant) {
    sigma = b.re_entrant * (1.0 + bound_margin);
    if (f.clip == LewisClip::none) f.clip = LewisClip::re_entrant;
  } else if (sigma >= b.looped) {
    sigma = b.looped * (1.0 - bound_margin);
    if (f.clip == LewisClip::none) f.clip = LewisClip::looped;
  }
  f.h0 = h0;
  f.sigma = sigma;

  // Lewis coefficients [R815 ch.3; von Kerczek & Tuck 1969]:
  //   c1 = (3 + 4 sigma/pi) + (1 - 4 sigma/pi) ((H0 - 1)/(H0 + 1))^2
  //   a3 = (-c1 + 3 + sqrt(9 - 2 c1))/c1,  a1 = (1 + a3)(H0 - 1)/(H0 + 1)
  // The other root of the quadratic gives looped contours and is rejected.
  const double r = (h0 - 1.0) / (h0 + 1.0);
  const double c1 = (3.0 + 4.0 * sigma / pi) + (1.0 - 4.0 * sigma / pi) * r * r;
  const double a3 = (-c1 + 3.0 + std::sqrt(std::max(0.0, 9.0 - 2.0 * c1))) / c1;
  const double a1 = (1.0 + a3) * r;
  f.a1 = a1;
  f.a3 = a3;
  f.scale = half_b / (1.0 + a1 + a3);  // M in [R815 ch.3]

  const bool bulb = sigma > b.bulbous;
  const bool tunnel = sigma > b.tunnelled;
  if (bulb && tunnel) {
    f.kind = LewisKind::bulbous_tunnelled;
  } else if (bulb) {
    f.kind = LewisKind::bulbous;
  } else if (tunnel) {
    f.kind = LewisKind::tunnelled;
  } else {
    f.kind = LewisKind::conventional;
  }
  return f;
}

ContourPoint lewis_contour(const LewisForm& f, double theta) {
  const double m = f.scale;
  return ContourPoint{m * ((1.0 + f.a1) * std::sin(theta) - f.a3 * std::sin(3.0 * theta)),
                      m * ((1.0 - f.a1) * std::cos(theta) + f.a3 * std::cos(3.0 * theta))};
}

double lewis_area(const LewisForm& f) {
  // A_s = (pi/2) M^2 (1 - a1^2 - 3 a3^2), which with M = (B_s/2)/(1 + a1 + a3) is the report's
  // sigma_s(a1, a3) relation.
  if (f.is_degenerate()) return 0.0;
  return 0.5 * pi * f.scale * f.scale * (1.0 - f.a1 * f.a1 - 3.0 * f.a3 * f.a3);
}

}  // namespace seastrip::ch03
