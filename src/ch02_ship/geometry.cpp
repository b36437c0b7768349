// ch02_ship/geometry.cpp — sectional geometry and the integration rules of ch.2.
#include <algorithm>
#include <array>
#include <cmath>

#include "ch02_ship/ch02_ship.hpp"
#include "core/constants.hpp"
#include "core/quadrature.hpp"

namespace seastrip::ch02 {

namespace {

// 3-point Gauss-Legendre on [-1, 1]: exact to degree 5.
constexpr std::array<double, 3> gauss_t{-0.7745966692414834, 0.0, 0.7745966692414834};
constexpr std::array<double, 3> gauss_w{5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};

/// Quadratic through (t0,f0),(t1,f1),(t2,f2) evaluated at t, and its derivative.
struct Quad {
  double t0, t1, t2, f0, f1, f2;
  [[nodiscard]] double value(double t) const {
    return f0 * (t - t1) * (t - t2) / ((t0 - t1) * (t0 - t2)) + f1 * (t - t0) * (t - t2) / ((t1 - t0) * (t1 - t2)) +
           f2 * (t - t0) * (t - t1) / ((t2 - t0) * (t2 - t1));
  }
  [[nodiscard]] double slope(double t) const {
    return f0 * (2 * t - t1 - t2) / ((t0 - t1) * (t0 - t2)) + f1 * (2 * t - t0 - t2) / ((t1 - t0) * (t1 - t2)) +
           f2 * (2 * t - t0 - t1) / ((t2 - t0) * (t2 - t1));
  }
};

/// The rule's nodes for a run of contour points first..last, appended to out: y(t), z(t) quadratic
/// in the point index t over pairs of segments (the last single segment on the quadratic through
/// the last three points); a run of one segment is straight.
void run_nodes(const std::vector<Point2>& p, std::size_t first, std::size_t last, const GaussRule& g,
               std::vector<ContourNode>& out) {
  const std::size_t n = last - first;  // segments
  if (n == 0) return;
  if (n == 1) {
    const Point2& a = p[first];
    const Point2& b = p[last];
    for (std::size_t k = 0; k < g.x.size(); ++k) {
      const double t = g.x[k];  // on [0, 1]
      out.push_back({a.y + t * (b.y - a.y), a.z + t * (b.z - a.z), b.y - a.y, b.z - a.z, g.w[k]});
    }
    return;
  }
  auto piece = [&](std::size_t i0, double a, double b) {
    // quadratic through points i0, i0+1, i0+2 with t = 0, 1, 2; t over [a, b]
    const Quad qy{0, 1, 2, p[i0].y, p[i0 + 1].y, p[i0 + 2].y};
    const Quad qz{0, 1, 2, p[i0].z, p[i0 + 1].z, p[i0 + 2].z};
    for (std::size_t k = 0; k < g.x.size(); ++k) {
      const double t = a + (b - a) * g.x[k];
      out.push_back({qy.value(t), qz.value(t), qy.slope(t), qz.slope(t), (b - a) * g.w[k]});
    }
  };
  std::size_t i = first;
  for (; i + 2 <= last; i += 2) piece(i, 0.0, 2.0);
  if (i < last) piece(last - 2, 1.0, 2.0);  // one segment left: quadratic through the last three
}

/// Turning angle at interior point i of a polyline [rad].
double turning(const std::vector<Point2>& p, std::size_t i) {
  const double ax = p[i].y - p[i - 1].y, az = p[i].z - p[i - 1].z;
  const double bx = p[i + 1].y - p[i].y, bz = p[i + 1].z - p[i].z;
  const double na = std::hypot(ax, az), nb = std::hypot(bx, bz);
  if (na == 0.0 || nb == 0.0) return pi;
  const double c = std::clamp((ax * bx + az * bz) / (na * nb), -1.0, 1.0);
  return std::acos(c);
}

// A change of direction of more than this between two segments is a knuckle (chine, bilge
// corner of a barge, the keel corner): the rule does not interpolate across it.
constexpr double knuckle_angle = 25.0 * pi / 180.0;

}  // namespace

std::vector<ContourNode> contour_rule(const std::vector<Point2>& p, int n_gauss) {
  std::vector<ContourNode> out;
  if (p.size() < 2) return out;
  // The two rules the program asks for, made once (ch.6 calls this per section and frequency; the
  // Newton iterations of gauss_legendre were a fifth of a run with ch.11's loads: same nodes, bits).
  static const GaussRule g3 = gauss_legendre(3, 0.0, 1.0), g6 = gauss_legendre(6, 0.0, 1.0);
  const GaussRule own = n_gauss == 3 || n_gauss == 6 ? GaussRule{} : gauss_legendre(n_gauss, 0.0, 1.0);
  const GaussRule& g = n_gauss == 3 ? g3 : n_gauss == 6 ? g6 : own;
  std::size_t first = 0;
  for (std::size_t i = 1; i < p.size(); ++i) {
    const bool end = (i + 1 == p.size());
    if (end || turning(p, i) > knuckle_angle) {
      run_nodes(p, first, i, g, out);
      first = i;
    }
  }
  return out;
}

Section section_geometry(double x, const std::vector<Point2>& offsets, double draught) {
  Section s;
  s.x = x;
  s.offsets = offsets;
  if (offsets.empty()) return s;
  s.top = offsets.back().z;
  for (const auto& p : offsets) s.top = std::max(s.top, p.z);

  // Wet contour: close to the centre line at the keel, clip at the waterline z = T.
  std::vector<Point2> c;
  if (offsets.front().y > 0.0) c.push_back({0.0, offsets.front().z});
  for (std::size_t i = 0; i < offsets.size(); ++i) {
    const Point2& p = offsets[i];
    if (p.z <= draught) {
      c.push_back(p);
      continue;
    }
    if (i > 0 && offsets[i - 1].z < draught) {
      const Point2& q = offsets[i - 1];
      const double f = (draught - q.z) / (p.z - q.z);
      c.push_back({q.y + f * (p.y - q.y), draught});
    }
    break;
  }
  // Remove repeated points (zero-length segments).
  std::vector<Point2> wet;
  for (const auto& p : c) {
    if (!wet.empty() && wet.back().y == p.y && wet.back().z == p.z) continue;
    wet.push_back(p);
  }
  s.wet_contour = wet;
  if (wet.empty()) return s;
  const double z_keel = wet.front().z;
  s.draught = std::max(0.0, draught - z_keel);
  // Waterline breadth: the contour reaches z = T only if it was clipped or ends there.
  s.breadth = (wet.back().z >= draught - 1e-12 * std::max(1.0, draught)) ? 2.0 * wet.back().y : 0.0;
  if (wet.size() < 2) return s;

  // Integrate between knuckles: int y dz, int y z dz (3 Gauss points per piece: exact, degree <= 5).
  double a_half = 0.0, mz_half = 0.0;
  for (const ContourNode& q : contour_rule(wet, 3)) {
    a_half += q.w * q.y * q.dz;
    mz_half += q.w * q.y * q.z * q.dz;
  }
  s.area = 2.0 * a_half;
  s.z_centroid = a_half > 0.0 ? mz_half / a_half : z_keel;
  if (s.breadth > 0.0 && s.draught > 0.0 && s.area > 0.0) {
    s.area_coefficient = s.area / (s.breadth * s.draught);
    s.h0 = s.breadth / (2.0 * s.draught);
  }
  return s;
}

double integrate_along_length(const std::vector<double>& x, const std::vector<double>& f) {
  const std::size_t n = x.size();
  if (n < 2) return 0.0;
  if (n == 2) return 0.5 * (f[0] + f[1]) * (x[1] - x[0]);
  double sum = 0.0;
  auto piece = [&](std::size_t i0, double a, double b) {
    const Quad q{x[i0], x[i0 + 1], x[i0 + 2], f[i0], f[i0 + 1], f[i0 + 2]};
    for (std::size_t k = 0; k < 3; ++k) {
      const double t = 0.5 * (a + b) + 0.5 * (b - a) * gauss_t[k];
      sum += 0.5 * (b - a) * gauss_w[k] * q.value(t);
    }
  };
  std::size_t i = 0;
  for (; i + 2 < n; i += 2) piece(i, x[i], x[i + 2]);
  if (i + 1 < n) piece(n - 3, x[n - 2], x[n - 1]);
  return sum;
}

}  // namespace seastrip::ch02
