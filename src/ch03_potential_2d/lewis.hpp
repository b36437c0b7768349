// ch03_potential_2d/lewis.hpp — Lewis conformal mapping of a ship section.
//
// Report 815, ch.3 (introduction, "Lewis transformation"); Lewis F.M. (1929) "The inertia of the
// water surrounding a vibrating ship", Trans. SNAME 37; coefficient formulas as in von Kerczek &
// Tuck (1969).  Tasai's section axes: x horizontal, y vertically DOWN, z = x + i y, and the
// exterior of the unit circle zeta = i e^alpha e^{-i theta} maps onto the exterior of the section by
//     z = M (zeta + a1/zeta + a3/zeta^3).
// On the contour (alpha = 0), theta measured from the downward vertical (keel at theta = 0):
//     x0 = M[(1 + a1) sin theta - a3 sin 3 theta],   y0 = M[(1 - a1) cos theta + a3 cos 3 theta].
//
// Inputs: waterline breadth B_s, draught D_s and immersed area A_s of one section.
// Output: LewisForm (a1, a3, M, and how the section was classified / clipped).
// Validity: the report accepts conventional, bulbous and tunnelled forms; a sigma_s outside the
// accepted range (re-entrant below, looped above) is moved to the nearest bound, and the report's
// guards B_s/2 >= 0.01 D_s and D_s >= 0.01 B_s/2 are applied.  The bounds were re-derived (see
// manual/ch03_potential_coefficients.md) because the report's OCR is unreadable there.
#pragma once

#include <string_view>

namespace seastrip::ch03 {

enum class LewisKind {
  conventional,       ///< above the re-entrant line, below the bulbous and tunnelled lines
  bulbous,            ///< breadth grows below the waterline (H0 < 1 side)
  tunnelled,          ///< keel rises at the centre line (H0 > 1 side)
  bulbous_tunnelled,  ///< both, below the looped bound
  degenerate,         ///< zero breadth or draught: no hydrodynamic section (ship ends)
};

std::string_view name(LewisKind k);

/// Why the input (H0, sigma_s) was changed before mapping.
enum class LewisClip {
  none,
  re_entrant,  ///< sigma_s was below the re-entrant bound: raised to it
  looped,      ///< sigma_s was above the non-symmetric/looped bound: lowered to it
  thin,        ///< B_s/2 < 0.01 D_s: breadth raised to 0.01 D_s for the mapping
  flat,        ///< D_s < 0.01 B_s/2: draught raised to 0.01 B_s/2 for the mapping
};

std::string_view name(LewisClip c);

struct LewisForm {
  double breadth = 0.0;      ///< waterline breadth B_s used for the mapping [m]
  double draught = 0.0;      ///< draught D_s used for the mapping [m]
  double h0 = 0.0;           ///< half-breadth to draught ratio H0 = B_s/(2 D_s) [-], after guards
  double sigma = 0.0;        ///< area coefficient sigma_s = A_s/(B_s D_s) [-], after clipping
  double sigma_input = 0.0;  ///< area coefficient of the actual section [-]
  double a1 = 0.0;           ///< Lewis coefficient a_1 [-]
  double a3 = 0.0;           ///< Lewis coefficient a_3 [-]
  double scale = 0.0;        ///< scale factor M = (B_s/2)/(1 + a1 + a3) [m]
  LewisKind kind = LewisKind::degenerate;
  LewisClip clip = LewisClip::none;

  [[nodiscard]] bool is_degenerate() const { return kind == LewisKind::degenerate; }
};

/// Bounds of sigma_s for a given H0 [R815 ch.3; re-derived, see the manual].
struct SigmaBounds {
  double re_entrant;  ///< lower bound: (3 pi/32)(2 - H0) for H0 <= 1, (3 pi/32)(2 - 1/H0) above
  double bulbous;     ///< (3 pi/32)(3 + H0/4)
  double tunnelled;   ///< (3 pi/32)(3 + 1/(4 H0))
  double looped;      ///< upper bound: (pi/32)(10 + H0 + 1/H0)
};
SigmaBounds sigma_bounds(double h0);

/// Map one section. breadth, draught, area >= 0 [m, m, m^2]. A section with zero breadth,
/// draught or area is returned as degenerate (all coefficients zero).
LewisForm lewis_form(double breadth, double draught, double area);

/// Points of the Lewis contour, Tasai axes (x to the side, y down): theta in [0, pi/2] [rad].
struct ContourPoint {
  double x;  ///< half-breadth [m]
  double y;  ///< depth below the waterline [m]
};
ContourPoint lewis_contour(const LewisForm& f, double theta);

/// Area of the Lewis contour below the waterline, both sides [m^2] (closed form).
double lewis_area(const LewisForm& f);

}  // namespace seastrip::ch03
