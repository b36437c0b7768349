// ch08_structural_loads/length_rule.cpp — see length_rule.hpp.
#include "ch08_structural_loads/length_rule.hpp"

#include <algorithm>

namespace seastrip::ch08::detail {

LengthRule::LengthRule(std::vector<double> x) : x_(std::move(x)) {
  const std::size_t n = x_.size();
  if (n < 2) return;
  if (n == 2) {
    pieces_.push_back({0, 2, x_[0], x_[1]});
    return;
  }
  std::size_t i = 0;
  for (; i + 2 < n; i += 2) pieces_.push_back({i, 3, x_[i], x_[i + 2]});
  if (i + 1 < n) pieces_.push_back({n - 3, 3, x_[n - 2], x_[n - 1]});
}

double LengthRule::basis(const Piece& p, std::size_t k, double t) const {
  // Lagrange basis polynomial k of the piece's nodes at t.
  double v = 1.0;
  for (std::size_t j = 0; j < p.n_nodes; ++j)
    if (j != k) v *= (t - x_[p.i0 + j]) / (x_[p.i0 + k] - x_[p.i0 + j]);
  return v;
}

std::vector<double> LengthRule::weights_to(double t) const {
  std::vector<double> w(x_.size(), 0.0);
  for (const Piece& p : pieces_) {
    if (t <= p.a) break;
    const double b = std::min(t, p.b);
    for (std::size_t k = 0; k < p.n_nodes; ++k) w[p.i0 + k] += gauss3(p.a, b, [&](double s) { return basis(p, k, s); });
    if (t < p.b) break;
  }
  return w;
}

}  // namespace seastrip::ch08::detail
