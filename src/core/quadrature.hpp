// core/quadrature.hpp — Gauss–Legendre rules, shared by the contour integrals of ch.3 (the
// multipole collocation/pressure nodes) and ch.6 (Froude–Krylov and diffraction integrals).
#pragma once

#include <vector>

namespace seastrip {

/// n-point Gauss–Legendre rule on [a, b], nodes ascending (exact for polynomials of degree 2n-1).
/// Nodes by Newton's iteration on P_n from the Tricomi-type first guess cos(pi (i + 3/4)/(n + 1/2))
/// (Abramowitz & Stegun 1964, 25.4.29); weights 2/((1 - t^2) P_n'(t)^2) scaled to [a, b].
struct GaussRule {
  std::vector<double> x, w;
};
GaussRule gauss_legendre(int n, double a, double b);

}  // namespace seastrip
