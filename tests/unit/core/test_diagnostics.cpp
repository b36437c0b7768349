// Diagnostics: aggregation of repeated warnings (guards issue 18 item 7: `seastrip section` wrote one
// "multipole fit poor" line per frequency, 10,000 lines for a fine frequency list).
#include <doctest/doctest.h>

#include <sstream>
#include <string>

#include "cli/section_tool.hpp"
#include "core/diagnostics.hpp"

using seastrip::Diagnostics;
using seastrip::Repeat;
using seastrip::SourceLoc;

namespace {
int count_lines(const std::string& s, const std::string& what) {
  int n = 0;
  std::istringstream in(s);
  std::string line;
  while (std::getline(in, line))
    if (line.find(what) != std::string::npos) ++n;
  return n;
}
}  // namespace

TEST_CASE("diagnostics: repeated warnings of one kind print one line with the range and the worst") {
  Diagnostics diag;
  const double residuals[] = {0.02, 0.5, 0.03, 0.1};
  const double omegas[] = {3.0, 1.5, 4.0, 2.0};
  for (int i = 0; i < 4; ++i)
    diag.repeated_warning({}, "omega = " + std::to_string(omegas[i]) + " rad/s: fit poor",
                          Repeat{"fit poor", "omega", "rad/s", omegas[i], "residual", residuals[i]});
  diag.warning("something else");
  REQUIRE(diag.all().size() == 2);
  CHECK(diag.n_warnings() == 2);
  const auto& d = diag.all()[0];
  CHECK(d.count == 4);
  CHECK(d.lo == 1.5);
  CHECK(d.hi == 4.0);
  CHECK(d.worst == 0.5);
  CHECK(d.worst_at == 1.5);
  CHECK(diag.render() ==
        "seastrip: warning: fit poor: 4 times, omega = 1.5 ... 4 rad/s; worst residual 0.5 at omega = 1.5 rad/s: "
        "omega = 1.500000 rad/s: fit poor\n"
        "seastrip: warning: something else\n");
}

TEST_CASE("diagnostics: a single occurrence of a repeatable warning prints its own message") {
  Diagnostics diag;
  diag.repeated_warning(SourceLoc{"a.dat", 3, 1}, "x = 2 m: thin", Repeat{"thin", "x", "m", 2.0, "ratio", 1.0});
  CHECK(diag.render() == "a.dat:3:1: warning: x = 2 m: thin\n");
  CHECK(diag.render(50, "seastrip section") == "a.dat:3:1: warning: x = 2 m: thin\n");
  Diagnostics other;
  other.warning("no place");
  CHECK(other.render(50, "seastrip section") == "seastrip section: warning: no place\n");
}

TEST_CASE("diagnostics: seastrip section at high xi writes one fit warning, not one per frequency") {
  // a wide, shallow section (B/T = 15) at 570 frequencies: the fit is poor at the lowest five; before
  // the aggregation each gave its own line
  std::ostringstream out, err;
  const int rc = seastrip::cli::run_section_tool({"--breadth", "30", "--draught", "2", "--area-coefficient", "0.95",
                                                  "--omega", "0.05:10:0.0175"},
                                                 out, err);
  CHECK(rc == 0);
  CHECK(count_lines(out.str(), ",heave,") == 570);
  const int n_fit = count_lines(err.str(), "multipole fit poor");
  INFO(err.str());
  CHECK(n_fit == 1);
  CHECK(err.str().find(": 5 times, omega = 0.05 ... 0.12 rad/s; worst relative residual ") != std::string::npos);
  CHECK(count_lines(err.str(), "warning") == 1);
}
