#include "core/error.hpp"

#include <cstdio>
#include <cstdlib>

#include <fmt/format.h>

namespace seastrip {

std::string describe(const CalcContext& where) {
  std::string s = where.chapter.empty() ? std::string("calculation") : where.chapter;
  if (where.section >= 0) s += fmt::format(", section {}", where.section);
  if (where.omega >= 0.0) s += fmt::format(", omega = {:.4f} rad/s", where.omega);
  if (where.heading_deg > -998.0) s += fmt::format(", heading = {:.1f} deg", where.heading_deg);
  if (where.speed_ms >= 0.0) s += fmt::format(", speed = {:.3f} m/s", where.speed_ms);
  return s;
}

void assertion_failed(const char* expr, const char* msg, const char* file, int line) {
  std::fprintf(stderr, "%s:%d: internal error: assertion '%s' failed: %s\n", file, line, expr, msg);
  std::abort();
}

}  // namespace seastrip
