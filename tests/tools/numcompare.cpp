// numcompare — our own numdiff: compares two text files token by token.
//
// usage: numcompare REFERENCE COMPUTED [--tol FILE] [--report]
//
// Lines and tokens must correspond one to one. In a text file tokens are split on blanks and on
// = , : ; ( ) [ ] |; in a CSV file (name ending in .csv, first line a header of column names) the
// cells are split on commas and each cell belongs to its column. Non-numeric tokens must match
// exactly. Numbers pass when
//   |a - b| <= max(atol, rtol * max(|a|, |b|), range * (max - min of the column), half a unit in the
//               last printed digit of the reference).
// NaN or Inf anywhere fails.
//
// Tolerance file (one directive a line, '#' starts a comment; anything else is an error, exit 2):
//   default rtol=1e-6 atol=1e-12
//   ignore-line "regex"            lines of the reference matching it are skipped
//   column PATTERN [rtol=R] [atol=A] [range=F] [phase[=AMPCOL]] [negligible=F] [group=C1+C2]
//       for CSV files: the cells of every column whose name matches PATTERN ('*' matches any run of
//       characters) use these tolerances instead of the default ones.
//       range=F      absolute floor F times the column's range (max - min over the reference, within
//                    its group), so that a column whose values are all of one small scale is
//                    compared in its own scale;
//       phase        the column is an angle in degrees, compared modulo 360; AMPCOL is the amplitude
//                    it belongs to (default: the name with "_phase_deg" removed, or "amplitude" for
//                    "phase_deg");
//       negligible=F with phase: the phase is not compared where the reference amplitude is at most
//                    F times the largest amplitude of its group (a phase of a zero is noise);
//       group=C1+C2  the rows that share the values of these columns (the ones the file has) form a
//                    group for range= and negligible= (e.g. group=dof+component: a roll column is
//                    not scaled by the surge values beside it).
//   The first matching column directive applies.
//
// --report: print what moved (per file, and per CSV column the largest change with its line) and
// exit 0 unless a file cannot be read; used when goldens are re-blessed.
//
// Exit 0 when equal within tolerance, 1 when not, 2 on a usage, tolerance-file or I/O problem.
#include <fnmatch.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct ColumnRule {
  std::string pattern;
  std::optional<double> rtol, atol;
  double range = 0.0;
  bool phase = false;
  std::string amplitude;  // for phase; empty = derived from the name
  double negligible = 0.0;
  std::vector<std::string> group;
};

struct Tol {
  double rtol = 1e-6;
  double atol = 1e-12;
  std::vector<std::regex> ignore;
  std::vector<ColumnRule> columns;
};

bool read_lines(const std::string& path, std::vector<std::string>& lines) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return false;
  std::string line;
  while (std::getline(f, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(line);
  }
  return true;
}

std::vector<std::string> text_tokens(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  auto flush = [&] {
    if (!cur.empty()) out.push_back(cur);
    cur.clear();
  };
  for (char c : s) {
    if (c == ' ' || c == '\t' || c == '=' || c == ',' || c == ':' || c == ';' || c == '(' || c == ')' || c == '[' ||
        c == ']' || c == '|') {
      flush();
    } else {
      cur += c;
    }
  }
  flush();
  return out;
}

std::vector<std::string> csv_cells(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == ',') {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

/// "nan", "inf", "-nan(ind)", "Infinity": what a non-finite double prints as.
bool non_finite_token(const std::string& t) {
  std::string s;
  for (char c : t) s += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (!s.empty() && (s[0] == '-' || s[0] == '+')) s.erase(0, 1);
  return s.rfind("nan", 0) == 0 || s == "inf" || s == "infinity";
}

bool as_number(const std::string& t, double& v, double& half_ulp) {
  // A number starts with a digit, a sign or a point (strtod would also take "nan" and "inf").
  if (t.empty()) return false;
  const char c0 = t[0];
  if (!(std::isdigit(static_cast<unsigned char>(c0)) || c0 == '-' || c0 == '+' || c0 == '.')) return false;
  std::string s = t;
  for (char& c : s)
    if (c == 'D' || c == 'd') c = 'E';
  const char* b = s.c_str();
  char* e = nullptr;
  v = std::strtod(b, &e);
  if (e == b || *e != '\0') return false;
  // half a unit in the last printed digit
  const std::size_t epos = s.find_first_of("eE");
  const std::string mant = s.substr(0, epos);
  const std::size_t dot = mant.find('.');
  int decimals = dot == std::string::npos ? 0 : static_cast<int>(mant.size() - dot - 1);
  int expo = epos == std::string::npos ? 0 : std::atoi(s.c_str() + epos + 1);
  half_ulp = 0.5 * std::pow(10.0, expo - decimals);
  return true;
}

bool parse_positive(const std::string& text, double& v) {
  char* e = nullptr;
  v = std::strtod(text.c_str(), &e);
  return e != text.c_str() && *e == '\0' && std::isfinite(v) && v >= 0.0;
}

/// Reads the tolerance file; every line must be understood. Returns false (with a message naming
/// file:line) on anything it does not know, so that a misspelt directive cannot leave a looser or
/// tighter tolerance silently in force.
bool read_tolerances(const std::string& path, Tol& tol) {
  std::vector<std::string> tl;
  if (!read_lines(path, tl)) {
    std::fprintf(stderr, "numcompare: cannot read %s\n", path.c_str());
    return false;
  }
  bool ok = true;
  auto bad = [&](std::size_t line, const std::string& what) {
    std::fprintf(stderr, "numcompare: %s:%zu: %s\n", path.c_str(), line + 1, what.c_str());
    ok = false;
  };
  for (std::size_t i = 0; i < tl.size(); ++i) {
    const std::string& l = tl[i];
    std::istringstream ss(l);
    std::string w;
    if (!(ss >> w) || w[0] == '#') continue;
    if (w == "default") {
      std::string kv;
      bool any = false;
      while (ss >> kv) {
        double v = 0;
        if (kv.rfind("rtol=", 0) == 0 && parse_positive(kv.substr(5), v)) {
          tol.rtol = v;
        } else if (kv.rfind("atol=", 0) == 0 && parse_positive(kv.substr(5), v)) {
          tol.atol = v;
        } else {
          bad(i, "'default' takes rtol=<number >= 0> and atol=<number >= 0>, found '" + kv + "'");
          continue;
        }
        any = true;
      }
      if (!any) bad(i, "'default' without rtol= or atol=");
    } else if (w == "ignore-line") {
      const std::size_t a = l.find('"'), b = l.rfind('"');
      if (a == std::string::npos || b <= a) {
        bad(i, "'ignore-line' takes a quoted regular expression");
        continue;
      }
      try {
        tol.ignore.emplace_back(l.substr(a + 1, b - a - 1));
      } catch (const std::regex_error&) {
        bad(i, "not a valid regular expression: " + l.substr(a, b - a + 1));
      }
    } else if (w == "column") {
      ColumnRule r;
      if (!(ss >> r.pattern)) {
        bad(i, "'column' takes a column name or pattern");
        continue;
      }
      std::string kv;
      while (ss >> kv) {
        double v = 0;
        const std::size_t eq = kv.find('=');
        const std::string key = kv.substr(0, eq);
        const std::string val = eq == std::string::npos ? std::string() : kv.substr(eq + 1);
        if (key == "rtol" && parse_positive(val, v)) {
          r.rtol = v;
        } else if (key == "atol" && parse_positive(val, v)) {
          r.atol = v;
        } else if (key == "range" && parse_positive(val, v)) {
          r.range = v;
        } else if (key == "negligible" && parse_positive(val, v)) {
          r.negligible = v;
        } else if (key == "phase") {
          r.phase = true;
          r.amplitude = val;
        } else if (key == "group" && !val.empty()) {
          std::string g;
          std::istringstream gs(val);
          while (std::getline(gs, g, '+'))
            if (!g.empty()) r.group.push_back(g);
        } else {
          bad(i, "'column' takes rtol=, atol=, range=, phase[=AMPCOL], negligible=, group=C1+C2; found '" + kv + "'");
        }
      }
      if (r.negligible > 0 && !r.phase) bad(i, "'negligible=' applies only to a 'phase' column");
      tol.columns.push_back(r);
    } else {
      bad(i, "unknown directive '" + w + "' (expected default, ignore-line or column)");
    }
  }
  return ok;
}

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

/// The per-cell tolerance of a CSV file, worked out once from the reference.
struct CellRule {
  double rtol = 0, atol = 0;
  std::vector<double> floor;  // per line: range floor (0 when none)
  bool phase = false;
  std::vector<char> skip;  // per line: phase of a negligible amplitude
  std::string name;
};

std::vector<CellRule> csv_rules(const std::vector<std::string>& ref, const Tol& tol, const std::vector<bool>& ignored) {
  const std::vector<std::string> header = csv_cells(ref[0]);
  std::vector<std::vector<std::string>> rows(ref.size());
  for (std::size_t i = 1; i < ref.size(); ++i)
    if (!ignored[i]) rows[i] = csv_cells(ref[i]);
  auto index_of = [&](const std::string& name) -> int {
    for (std::size_t c = 0; c < header.size(); ++c)
      if (header[c] == name) return static_cast<int>(c);
    return -1;
  };
  auto value = [&](std::size_t i, int c, double& v) {
    double h = 0;
    return c >= 0 && static_cast<std::size_t>(c) < rows[i].size() &&
           as_number(rows[i][static_cast<std::size_t>(c)], v, h);
  };
  std::vector<CellRule> out(header.size());
  for (std::size_t c = 0; c < header.size(); ++c) {
    CellRule& cr = out[c];
    cr.name = header[c];
    cr.rtol = tol.rtol;
    cr.atol = tol.atol;
    cr.floor.assign(ref.size(), 0.0);
    cr.skip.assign(ref.size(), 0);
    const ColumnRule* rule = nullptr;
    for (const auto& r : tol.columns)
      if (fnmatch(r.pattern.c_str(), header[c].c_str(), 0) == 0) {
        rule = &r;
        break;
      }
    if (!rule) continue;
    if (rule->rtol) cr.rtol = *rule->rtol;
    if (rule->atol) cr.atol = *rule->atol;
    cr.phase = rule->phase;
    // group key of every line
    std::vector<int> gcols;
    for (const auto& g : rule->group)
      if (index_of(g) >= 0) gcols.push_back(index_of(g));
    std::map<std::string, std::vector<std::size_t>> groups;
    for (std::size_t i = 1; i < ref.size(); ++i) {
      if (ignored[i]) continue;
      std::string key;
      for (int g : gcols)
        if (static_cast<std::size_t>(g) < rows[i].size()) key += rows[i][static_cast<std::size_t>(g)] + '\x1f';
      groups[key].push_back(i);
    }
    int amp = -1;
    if (cr.phase) {
      std::string a = rule->amplitude;
      if (a.empty()) a = header[c] == "phase_deg" ? "amplitude" : header[c].substr(0, header[c].rfind("_phase_deg"));
      amp = index_of(a);
    }
    for (const auto& [key, lines] : groups) {
      double lo = INFINITY, hi = -INFINITY, amax = 0.0;
      for (std::size_t i : lines) {
        double v = 0;
        if (value(i, static_cast<int>(c), v)) {
          lo = std::min(lo, v);
          hi = std::max(hi, v);
        }
        if (value(i, amp, v)) amax = std::max(amax, std::abs(v));
      }
      const double fl = (hi >= lo) ? rule->range * (hi - lo) : 0.0;
      for (std::size_t i : lines) {
        cr.floor[i] = fl;
        double v = 0;
        if (cr.phase && rule->negligible > 0 && value(i, amp, v) && std::abs(v) <= rule->negligible * amax)
          cr.skip[i] = 1;
      }
    }
  }
  return out;
}

struct Moved {
  double largest = 0.0;  // largest |diff| beyond half a printed unit
  double rel = 0.0;
  std::size_t line = 0;
  std::string from, to;
  long count = 0;
};

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  std::string tol_path;
  bool report = false;
  std::vector<std::string> files;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--tol" && i + 1 < args.size()) {
      tol_path = args[++i];
    } else if (args[i] == "--report") {
      report = true;
    } else {
      files.push_back(args[i]);
    }
  }
  if (files.size() != 2) {
    std::fprintf(stderr, "usage: numcompare REFERENCE COMPUTED [--tol FILE] [--report]\n");
    return 2;
  }
  Tol tol;
  if (!tol_path.empty() && !read_tolerances(tol_path, tol)) return 2;
  std::vector<std::string> ref, cmp;
  if (!read_lines(files[0], ref) || !read_lines(files[1], cmp)) {
    std::fprintf(stderr, "numcompare: cannot read %s or %s\n", files[0].c_str(), files[1].c_str());
    return 2;
  }
  const char* name = files[1].c_str();
  if (ref.size() != cmp.size()) {
    std::fprintf(stderr, "numcompare: %s has %zu lines, %s has %zu\n", files[0].c_str(), ref.size(), name, cmp.size());
    if (report) return 0;
    return 1;
  }
  std::vector<bool> ignored(ref.size(), false);
  for (std::size_t i = 0; i < ref.size(); ++i)
    for (const auto& re : tol.ignore)
      if (std::regex_search(ref[i], re)) ignored[i] = true;
  const bool csv = ends_with(files[0], ".csv") && !ref.empty();
  std::vector<CellRule> rules;
  if (csv) rules = csv_rules(ref, tol, ignored);

  long compared = 0, ignored_lines = 0, failed = 0, skipped = 0;
  double max_rel = 0.0;
  std::map<std::string, Moved> moved;  // by column (CSV) or "" (text)
  for (std::size_t i = 0; i < ref.size(); ++i) {
    if (ignored[i]) {
      ++ignored_lines;
      continue;
    }
    const auto a = csv ? csv_cells(ref[i]) : text_tokens(ref[i]);
    const auto b = csv ? csv_cells(cmp[i]) : text_tokens(cmp[i]);
    if (a.size() != b.size()) {
      std::fprintf(stderr, "%s:%zu: %zu tokens in the reference, %zu computed\n  ref: %s\n  new: %s\n", name, i + 1,
                   a.size(), b.size(), ref[i].c_str(), cmp[i].c_str());
      ++failed;
      continue;
    }
    for (std::size_t k = 0; k < a.size(); ++k) {
      const CellRule* cr = (csv && i > 0 && k < rules.size()) ? &rules[k] : nullptr;
      if (non_finite_token(b[k])) {
        std::fprintf(stderr, "%s:%zu: token %zu is not finite: \"%s\"\n", name, i + 1, k + 1, b[k].c_str());
        ++failed;
        continue;
      }
      double x = 0, y = 0, hx = 0, hy = 0;
      const bool nx = as_number(a[k], x, hx), ny = as_number(b[k], y, hy);
      if (nx && ny) {
        if (cr && cr->skip[i]) {
          ++skipped;
          continue;
        }
        ++compared;
        if (!std::isfinite(x) || !std::isfinite(y)) {
          std::fprintf(stderr, "%s:%zu: token %zu is not finite (%s vs %s)\n", name, i + 1, k + 1, a[k].c_str(),
                       b[k].c_str());
          ++failed;
          continue;
        }
        double d = std::abs(x - y);
        if (cr && cr->phase) d = std::abs(std::remainder(x - y, 360.0));
        const double rtol = cr ? cr->rtol : tol.rtol;
        const double atol = cr ? cr->atol : tol.atol;
        const double floor = cr ? cr->floor[i] : 0.0;
        const double scale = (cr && cr->phase) ? 180.0 : std::max(std::abs(x), std::abs(y));
        const double allowed = std::max({atol, rtol * scale, floor, hx});
        const double rel = d / std::max(std::abs(x), 1e-300);
        if (d > hx) {
          Moved& m = moved[cr ? cr->name : std::string()];
          ++m.count;
          if (d > m.largest) {
            m.largest = d;
            m.rel = rel;
            m.line = i + 1;
            m.from = a[k];
            m.to = b[k];
          }
        }
        if (d > allowed) {
          if (!report)
            std::fprintf(stderr,
                         "%s:%zu: token %zu%s%s: reference %s, computed %s, |diff| %.3e, rel %.3e, allowed %.3e\n",
                         name, i + 1, k + 1, cr ? " " : "", cr ? cr->name.c_str() : "", a[k].c_str(), b[k].c_str(), d,
                         rel, allowed);
          ++failed;
        } else if (d > hx) {
          max_rel = std::max(max_rel, rel);
        }
      } else if (a[k] != b[k]) {
        if (!report)
          std::fprintf(stderr, "%s:%zu: token %zu: reference \"%s\", computed \"%s\"\n", name, i + 1, k + 1,
                       a[k].c_str(), b[k].c_str());
        ++failed;
      }
    }
  }
  if (report) {
    if (moved.empty() && failed == 0) {
      std::printf("  %s: unchanged\n", name);
    } else {
      std::printf("  %s: %ld beyond tolerance\n", name, failed);
      for (const auto& [col, m] : moved)
        std::printf("    %-28s %6ld moved, largest at line %zu: %s -> %s (|diff| %.3e, rel %.3e)\n",
                    col.empty() ? "(numbers)" : col.c_str(), m.count, m.line, m.from.c_str(), m.to.c_str(), m.largest,
                    m.rel);
    }
    return 0;
  }
  std::printf(
      "numcompare %s: %ld numbers compared, %ld skipped (phase of a negligible amplitude), %ld lines ignored, "
      "%ld failed, max rel diff %.3e\n",
      name, compared, skipped, ignored_lines, failed, max_rel);
  return failed == 0 ? 0 : 1;
}
