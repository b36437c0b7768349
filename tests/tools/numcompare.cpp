// numcompare — our own numdiff: compares two text files token by token.
//
// usage: numcompare REFERENCE COMPUTED [--tol FILE]
// Lines and tokens (split on blanks and on = , : ; ( ) [ ] |) must correspond one to one.
// Non-numeric tokens must match exactly. Numbers pass when
//   |a - b| <= max(atol, rtol * max(|a|, |b|), half a unit in the last printed digit of the reference).
// NaN or Inf anywhere fails. Tolerance file lines:
//   default rtol=1e-6 atol=1e-12
//   ignore-line "regex"           (lines of the reference matching it are skipped)
// Exit 0 when equal within tolerance, 1 when not, 2 on a usage or I/O problem.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct Tol {
  double rtol = 1e-6;
  double atol = 1e-12;
  std::vector<std::regex> ignore;
};

bool read_lines(const char* path, std::vector<std::string>& lines) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return false;
  std::string line;
  while (std::getline(f, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(line);
  }
  return true;
}

std::vector<std::string> tokens(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  auto flush = [&] {
    if (!cur.empty()) out.push_back(cur);
    cur.clear();
  };
  for (char c : s) {
    if (c == ' ' || c == '\t' || c == '=' || c == ',' || c == ':' || c == ';' || c == '(' || c == ')' ||
        c == '[' || c == ']' || c == '|') {
      flush();
    } else {
      cur += c;
    }
  }
  flush();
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

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3 && argc != 5) {
    std::fprintf(stderr, "usage: numcompare REFERENCE COMPUTED [--tol FILE]\n");
    return 2;
  }
  Tol tol;
  if (argc == 5) {
    std::vector<std::string> tl;
    if (!read_lines(argv[4], tl)) {
      std::fprintf(stderr, "numcompare: cannot read %s\n", argv[4]);
      return 2;
    }
    for (const auto& l : tl) {
      std::istringstream ss(l);
      std::string w;
      ss >> w;
      if (w == "default") {
        std::string kv;
        while (ss >> kv) {
          if (kv.rfind("rtol=", 0) == 0) tol.rtol = std::atof(kv.c_str() + 5);
          if (kv.rfind("atol=", 0) == 0) tol.atol = std::atof(kv.c_str() + 5);
        }
      } else if (w == "ignore-line") {
        const std::size_t a = l.find('"'), b = l.rfind('"');
        if (a != std::string::npos && b > a) tol.ignore.emplace_back(l.substr(a + 1, b - a - 1));
      }
    }
  }
  std::vector<std::string> ref, cmp;
  if (!read_lines(argv[1], ref) || !read_lines(argv[2], cmp)) {
    std::fprintf(stderr, "numcompare: cannot read %s or %s\n", argv[1], argv[2]);
    return 2;
  }
  if (ref.size() != cmp.size()) {
    std::fprintf(stderr, "numcompare: %s has %zu lines, %s has %zu\n", argv[1], ref.size(), argv[2], cmp.size());
    return 1;
  }
  long compared = 0, ignored = 0, failed = 0;
  double max_rel = 0.0;
  for (std::size_t i = 0; i < ref.size(); ++i) {
    bool skip = false;
    for (const auto& re : tol.ignore)
      if (std::regex_search(ref[i], re)) skip = true;
    if (skip) {
      ++ignored;
      continue;
    }
    const auto a = tokens(ref[i]);
    const auto b = tokens(cmp[i]);
    if (a.size() != b.size()) {
      std::fprintf(stderr, "%s:%zu: %zu tokens in the reference, %zu computed\n  ref: %s\n  new: %s\n", argv[2], i + 1,
                   a.size(), b.size(), ref[i].c_str(), cmp[i].c_str());
      ++failed;
      continue;
    }
    for (std::size_t k = 0; k < a.size(); ++k) {
      if (non_finite_token(b[k])) {
        std::fprintf(stderr, "%s:%zu: token %zu is not finite: \"%s\"\n", argv[2], i + 1, k + 1, b[k].c_str());
        ++failed;
        continue;
      }
      double x = 0, y = 0, hx = 0, hy = 0;
      const bool nx = as_number(a[k], x, hx), ny = as_number(b[k], y, hy);
      if (nx && ny) {
        ++compared;
        if (!std::isfinite(x) || !std::isfinite(y)) {
          std::fprintf(stderr, "%s:%zu: token %zu is not finite (%s vs %s)\n", argv[2], i + 1, k + 1, a[k].c_str(),
                       b[k].c_str());
          ++failed;
          continue;
        }
        const double d = std::abs(x - y);
        const double allowed = std::max({tol.atol, tol.rtol * std::max(std::abs(x), std::abs(y)), hx});
        const double rel = d / std::max(std::abs(x), 1e-300);
        if (d > allowed) {
          std::fprintf(stderr, "%s:%zu: token %zu: reference %s, computed %s, |diff| %.3e, rel %.3e, allowed %.3e\n",
                       argv[2], i + 1, k + 1, a[k].c_str(), b[k].c_str(), d, rel, allowed);
          ++failed;
        } else if (d > hx) {
          max_rel = std::max(max_rel, rel);
        }
      } else if (a[k] != b[k]) {
        std::fprintf(stderr, "%s:%zu: token %zu: reference \"%s\", computed \"%s\"\n", argv[2], i + 1, k + 1,
                     a[k].c_str(), b[k].c_str());
        ++failed;
      }
    }
  }
  std::printf("numcompare %s: %ld numbers compared, %ld lines ignored, %ld failed, max rel diff %.3e\n", argv[2],
              compared, ignored, failed, max_rel);
  return failed == 0 ? 0 : 1;
}
