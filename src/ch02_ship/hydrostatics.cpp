// ch02_ship/hydrostatics.cpp — displacement, centres, metacentres and coefficients of form.
// Textbook definitions (e.g. Rawson & Tupper, Basic Ship Theory), as used by R815 ch.2.
#include <algorithm>
#include <cmath>

#include "ch02_ship/ch02_ship.hpp"

namespace seastrip::ch02 {

Hydrostatics hydrostatics(const std::vector<Section>& sections, double lpp, double breadth, double draught, double rho,
                          double kg) {
  Hydrostatics h;
  const std::size_t n = sections.size();
  std::vector<double> x(n), a(n), ax(n), az(n), bw(n), bwx(n), bw3(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Section& s = sections[i];
    x[i] = s.x;
    a[i] = s.area;
    ax[i] = s.area * s.x;
    az[i] = s.area * s.z_centroid;
    bw[i] = s.breadth;
    bwx[i] = s.breadth * s.x;
    bw3[i] = s.breadth * s.breadth * s.breadth;
    h.max_breadth = std::max(h.max_breadth, s.breadth);
  }
  h.volume = integrate_along_length(x, a);
  h.displacement = rho * h.volume;
  h.lcb = h.volume > 0.0 ? integrate_along_length(x, ax) / h.volume : 0.0;
  h.kb = h.volume > 0.0 ? integrate_along_length(x, az) / h.volume : 0.0;
  h.waterplane_area = integrate_along_length(x, bw);
  h.lcf = h.waterplane_area > 0.0 ? integrate_along_length(x, bwx) / h.waterplane_area : 0.0;
  h.it = integrate_along_length(x, bw3) / 12.0;  // int (2/3) y_w^3 dx with y_w = B_s/2
  std::vector<double> bwl(n);
  for (std::size_t i = 0; i < n; ++i) bwl[i] = bw[i] * (x[i] - h.lcf) * (x[i] - h.lcf);
  h.il = integrate_along_length(x, bwl);
  if (h.volume > 0.0) {
    h.bm_t = h.it / h.volume;
    h.bm_l = h.il / h.volume;
  }
  h.km_t = h.kb + h.bm_t;
  h.km_l = h.kb + h.bm_l;
  h.gm_t = h.km_t - kg;
  h.gm_l = h.km_l - kg;

  // Midship area at x = L_pp/2, interpolated linearly between the neighbouring stations.
  const double xm = 0.5 * lpp;
  if (n > 0) {
    if (xm <= x.front()) {
      h.midship_area = a.front();
    } else if (xm >= x.back()) {
      h.midship_area = a.back();
    } else {
      const auto it = std::upper_bound(x.begin(), x.end(), xm);
      const std::size_t j = static_cast<std::size_t>(it - x.begin());
      const double f = (xm - x[j - 1]) / (x[j] - x[j - 1]);
      h.midship_area = a[j - 1] + f * (a[j] - a[j - 1]);
    }
  }
  h.cb = h.volume / (lpp * breadth * draught);
  h.cm = h.midship_area / (breadth * draught);
  h.cp = h.midship_area > 0.0 ? h.volume / (h.midship_area * lpp) : 0.0;
  h.cwp = h.waterplane_area / (lpp * breadth);
  return h;
}

bool mass_distribution_matches(double mass, double xg, double kg, const Loading& loading, double lpp, double draught) {
  return std::abs(mass - loading.mass) <= 0.005 * loading.mass && std::abs(xg - loading.xg) <= 0.005 * lpp &&
         std::abs(kg - loading.kg) <= 0.02 * draught;
}

}  // namespace seastrip::ch02
