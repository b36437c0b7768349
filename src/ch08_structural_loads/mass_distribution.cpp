// ch08_structural_loads/mass_distribution.cpp — the mass distribution m'(x), z_g'(x), i_xx'(x),
// its check against the loading, and the still-water loads [R815 ch.8 input, 8.1].
// Local names: m' (mass per metre), z_g' (its centre height, here above the still-water line),
// z_G (G above the still-water line), x = x_b (forward of G), as in
// manual/theory/ch08_structural_loads.md.
#include <cmath>
#include <limits>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "ch08_structural_loads/ch08_structural_loads.hpp"
#include "ch08_structural_loads/length_rule.hpp"
#include "core/error.hpp"

namespace seastrip::ch08 {

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

struct Moments {
  double m0 = 0, m1 = 0, m2 = 0;  // int m', int m' x, int m' x^2
  double z1 = 0, z2 = 0, xz = 0;  // int m' zt, int m' zt^2, int m' x zt   (zt = z_g' - z_G)
  double k2 = 0;                  // int m' k_xx'^2
};

Moments moments(const MassDistribution& md, double zG) {
  using detail::mass_integral;
  Moments r;
  r.m0 = mass_integral(md, inf, [](double, double m, const MassSegment&) { return m; });
  r.m1 = mass_integral(md, inf, [](double x, double m, const MassSegment&) { return m * x; });
  r.m2 = mass_integral(md, inf, [](double x, double m, const MassSegment&) { return m * x * x; });
  r.z1 = mass_integral(md, inf, [&](double, double m, const MassSegment& s) { return m * (s.zg - zG); });
  r.z2 = mass_integral(md, inf, [&](double, double m, const MassSegment& s) { return m * (s.zg - zG) * (s.zg - zG); });
  r.xz = mass_integral(md, inf, [&](double x, double m, const MassSegment& s) { return m * x * (s.zg - zG); });
  r.k2 = mass_integral(md, inf, [](double, double m, const MassSegment& s) { return m * s.kxx * s.kxx; });
  return r;
}

CalcContext here() {
  CalcContext c;
  c.chapter = "ch.8 (mass distribution)";
  return c;
}

}  // namespace

MassDistribution mass_distribution(const ch02::Ship& ship, const std::vector<MassInterval>& cards, Diagnostics& diag) {
  MassDistribution md;
  const auto& ld = ship.loading;
  const double T = ship.draught;
  const double zG = ld.kg - T;  // called z_G in [R815 ch.5]
  const double M = ld.mass;     // rho nabla
  const std::size_t n = ship.n_sections();
  if (n < 2) return md;
  const double xA = ship.sections.front().x - ld.xg, xF = ship.sections.back().x - ld.xg;

  if (cards.empty()) {
    // Default: m' = rho A_s (c0 + c1 x + c2 x^2), linear between stations, all at the height of G,
    // own roll gyradius k_xx: mass, LCG and I_yy of the loading exactly.
    md.defaulted = true;
    std::array<MassDistribution, 3> basis;
    for (int k = 0; k < 3; ++k)
      for (std::size_t i = 0; i + 1 < n; ++i) {
        const double xa = ship.sections[i].x - ld.xg, xb = ship.sections[i + 1].x - ld.xg;
        basis[static_cast<std::size_t>(k)].segments.push_back(
            {xa, xb, ship.rho * ship.sections[i].area * std::pow(xa, k),
             ship.rho * ship.sections[i + 1].area * std::pow(xb, k), zG, ld.kxx});
      }
    std::array<Moments, 3> bm{moments(basis[0], zG), moments(basis[1], zG), moments(basis[2], zG)};
    const double iyy = M * ld.kyy * ld.kyy;
    Eigen::Matrix3d A;
    A << bm[0].m0, bm[1].m0, bm[2].m0, bm[0].m1, bm[1].m1, bm[2].m1, bm[0].m2, bm[1].m2, bm[2].m2;
    Eigen::Vector3d c = A.fullPivLu().solve(Eigen::Vector3d(M, 0.0, iyy));
    auto density = [&](std::size_t i, const Eigen::Vector3d& cc) {
      const double x = ship.sections[i].x - ld.xg;
      return ship.rho * ship.sections[i].area * (cc(0) + cc(1) * x + cc(2) * x * x);
    };
    bool positive = c.allFinite();
    for (std::size_t i = 0; i < n && positive; ++i) positive = density(i, c) >= 0.0;
    if (!positive) {
      // k_yy too small (or too large) for a positive quadratic: keep mass and LCG (c2 = 0); the
      // rest of I_yy becomes local rotary inertia (r2_pitch), reported.
      Eigen::Matrix2d A2;
      A2 << bm[0].m0, bm[1].m0, bm[0].m1, bm[1].m1;
      const Eigen::Vector2d c2 = A2.fullPivLu().solve(Eigen::Vector2d(M, 0.0));
      c = Eigen::Vector3d(c2(0), c2(1), 0.0);
      md.quadratic_default = false;
      diag.warning(
          fmt::format("ch.8: the default mass distribution rho A_s (c0 + c1 x + c2 x^2) cannot give "
                      "k_yy = {:.4g} m with a positive mass per metre; c2 = 0 is used and the "
                      "difference in I_yy is a local rotary inertia",
                      ld.kyy));
    }
    for (std::size_t i = 0; i + 1 < n; ++i)
      md.segments.push_back(
          {ship.sections[i].x - ld.xg, ship.sections[i + 1].x - ld.xg, density(i, c), density(i + 1, c), zG, ld.kxx});
  } else {
    md.defaulted = false;
    for (const MassInterval& iv : cards) {
      // Linear density over the interval with the card's mass and centre: m' = (m/l)(1 + 12 e (x - x_m)/l^2).
      const double l = iv.x_fore - iv.x_aft, xm = 0.5 * (iv.x_aft + iv.x_fore), e = iv.xg - xm;
      const double m0 = iv.mass / l;
      md.segments.push_back(
          {iv.x_aft - ld.xg, iv.x_fore - ld.xg, m0 * (1.0 - 6.0 * e / l), m0 * (1.0 + 6.0 * e / l), iv.zg - T, iv.kxx});
    }
  }

  // Integrals as given, and the check against the loading.
  const Moments g = moments(md, zG);
  md.mass = g.m0;
  md.xg = g.m0 > 0.0 ? ld.xg + g.m1 / g.m0 : 0.0;
  md.kg = g.m0 > 0.0 ? ld.kg + g.z1 / g.m0 : 0.0;
  if (!md.defaulted) {
    const SourceLoc at = cards.front().loc;
    const double dm = (md.mass - M) / M, dx = md.xg - ld.xg, dz = md.kg - ld.kg;
    const std::string what = fmt::format(
        "MASS_DISTRIBUTION: total {:.6g} t, LCG {:.4f} m, KG {:.4f} m; the loading (ch.2) has "
        "rho nabla = {:.6g} t, LCG {:.4f} m, KG {:.4f} m",
        md.mass / 1000.0, md.xg, md.kg, M / 1000.0, ld.xg, ld.kg);
    if (!ch02::mass_distribution_matches(md.mass, md.xg, md.kg, ld, ship.lpp, T)) {
      const std::string msg = what +
                              ": they differ by more than 0.5 % of the mass, 0.5 % of L_pp or 2 % of "
                              "T; the loads would not be in equilibrium with the motions of ch.7";
      diag.error(at, msg);
      throw CalcError(here(), msg);
    }
    if (std::abs(dm) > 1e-6 || std::abs(dx) > 1e-6 * ship.lpp || std::abs(dz) > 1e-6 * T) {
      diag.warning(at, what +
                           ": a linear correction over the length and a vertical shift make them equal "
                           "(manual/ch08_loads.md)");
      // Vertical shift of every z_g', then one linear segment over the length with the missing mass
      // and first moment.
      for (MassSegment& s : md.segments) s.zg -= g.z1 / g.m0;
      const double L = xF - xA, dM = M - g.m0, dS = -g.m1;
      // int over [xA, xF] of linear (ma, mb): L (ma + mb)/2 = dM; first moment = dS.
      // With u = (ma + mb)/2, v = (mb - ma)/2: int = L u; int x = L u x_m + v L^2/6.
      const double xm = 0.5 * (xA + xF);
      const double u = dM / L, v = (dS - L * u * xm) * 6.0 / (L * L);
      md.segments.push_back({xA, xF, u - v, u + v, zG, 0.0});
    }
  }
  const Moments c = moments(md, zG);
  md.ixx = c.k2 + c.z2;
  md.iyy = c.m2 + c.z2;
  md.izz = c.m2;
  md.product_xz = c.xz;
  md.r2_roll = (M * ld.kxx * ld.kxx - md.ixx) / M;
  md.r2_pitch = (M * ld.kyy * ld.kyy - md.iyy) / M;
  md.r2_yaw = (M * ld.kzz * ld.kzz - md.izz) / M;
  auto check = [&](double r2, double k, const char* axis) {
    if (r2 < -1e-9 * k * k)
      diag.warning(
          fmt::format("ch.8: the mass distribution's point masses give more {} inertia than the "
                      "loading's radius of gyration {:.4g} m; a negative local rotary inertia "
                      "({:.4g} m^2 per unit mass) keeps the loads in equilibrium",
                      axis, k, r2));
  };
  check(md.r2_roll, ld.kxx, "roll");
  check(md.r2_pitch, ld.kyy, "pitch");
  check(md.r2_yaw, ld.kzz, "yaw");
  if (std::abs(md.product_xz) > 1e-3 * M * ld.kyy * ld.kyy)
    diag.warning(
        fmt::format("ch.8: the mass distribution has a product of inertia int m' x (z_g' - z_G) = "
                    "{:.4g} kg m^2, which ch.7 neglects: the roll/yaw loads do not close exactly",
                    md.product_xz));
  return md;
}

StillWaterLoads still_water_loads(const ch02::Ship& ship, const MassDistribution& md) {
  StillWaterLoads sw;
  const std::size_t n = ship.n_sections();
  if (n < 2) return sw;
  const double xg = ship.loading.xg, rg = ship.rho * ship.g, g = ship.g;
  std::vector<double> x(n), A(n), B(n);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = ship.sections[i].x - xg;
    A[i] = ship.sections[i].area;
    B[i] = ship.sections[i].breadth;
  }
  const detail::LengthRule rule(x);
  const std::vector<double> W = rule.weights_to(inf);
  double vol = 0, vx = 0, aw = 0, s1 = 0, s2 = 0;
  for (std::size_t i = 0; i < n; ++i) {
    vol += W[i] * A[i];
    vx += W[i] * A[i] * x[i];
    aw += W[i] * B[i];
    s1 += W[i] * B[i] * x[i];
    s2 += W[i] * B[i] * x[i] * x[i];
  }
  const double mass = detail::mass_integral(md, inf, [](double, double m, const MassSegment&) { return m; });
  const double mx = detail::mass_integral(md, inf, [](double xx, double m, const MassSegment&) { return m * xx; });
  // Linearised equilibrium [R815 ch.8.1]: an extra immersion B_s (delta - x d1) balances the force
  // and the moment about G (x_b forward of G). The trim reported is theta_s = -d1 (bow down > 0),
  // so the immersion applied below is B_s (delta + x theta_s), the very one solved for.
  Eigen::Matrix2d K;
  K << aw, -s1, s1, -s2;
  const Eigen::Vector2d d = K.fullPivLu().solve(Eigen::Vector2d(mass / ship.rho - vol, mx / ship.rho - vx));
  sw.sinkage = d(0);
  sw.trim = -d(1);  // theta_s: immersion B_s (delta + x theta_s), theta_s > 0 sinks the bow
  for (std::size_t j = 0; j < n; ++j) {
    const double t = x[j];
    const std::vector<double> w = j + 1 == n ? W : rule.weights_to(t);
    double D = 0.0, Mb = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const double q = rg * (A[i] + B[i] * (sw.sinkage + x[i] * sw.trim));  // rho g (A_s + B_s (delta + x theta_s))
      D += w[i] * q;
      Mb += w[i] * (t - x[i]) * q;
    }
    const double tt = j + 1 == n ? inf : t;
    D -= g * detail::mass_integral(md, tt, [](double, double m, const MassSegment&) { return m; });
    Mb -= g * detail::mass_integral(md, tt, [&](double xx, double m, const MassSegment&) { return (t - xx) * m; });
    sw.x.push_back(ship.sections[j].x);
    sw.shear.push_back(D);
    sw.bending.push_back(Mb);
  }
  return sw;
}

}  // namespace seastrip::ch08
