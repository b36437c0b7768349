// deck/hull_import.cpp — XYZ point tables and PDStrip-style section files -> StationCard values.
#include "deck/hull_import.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstddef>
#include <limits>

#include <fmt/format.h>

#include "deck/card_reader.hpp"

namespace seastrip::deck {

namespace {

struct HullToken {
  std::string text;
  SourceLoc loc;
  std::size_t line = 0;  ///< index into Lines::text
};

struct Lines {
  std::vector<std::string> text;         ///< every line, line ends removed
  std::vector<std::vector<HullToken>> tokens;  ///< value tokens per line (comments removed)
};

Lines split(const std::string& file, const std::string& text) {
  Lines out;
  std::size_t pos = 0;
  if (text.size() >= 3 && text.compare(0, 3, "\xEF\xBB\xBF") == 0) pos = 3;  // UTF-8 byte-order mark
  while (pos <= text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(pos, end - pos);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::vector<HullToken> toks;
    std::size_t i = 0;
    while (i < line.size()) {
      const char ch = line[i];
      if (ch == '#' || ch == '!') break;
      if (ch == ' ' || ch == '\t' || ch == ',') {
        ++i;
        continue;
      }
      std::size_t j = i;
      while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != ',' && line[j] != '#' &&
             line[j] != '!')
        ++j;
      HullToken t;
      t.text = line.substr(i, j - i);
      t.loc = SourceLoc{file, static_cast<int>(out.text.size()) + 1, static_cast<int>(i) + 1};
      t.line = out.text.size();
      toks.push_back(std::move(t));
      i = j;
    }
    out.text.push_back(std::move(line));
    out.tokens.push_back(std::move(toks));
    if (end == text.size()) break;
    pos = end + 1;
  }
  return out;
}

struct Reader {
  const std::string& file;
  const Lines& lines;
  Diagnostics& diag;

  void error(const HullToken& t, const std::string& msg) {
    diag.error(t.loc, msg, lines.text[t.line], static_cast<int>(std::max<std::size_t>(1, t.text.size())));
  }
  bool number(const HullToken& t, const char* what, double& v) {
    if (parse_number(t.text, v) && std::isfinite(v)) return true;
    error(t, fmt::format("{} must be a number; found \"{}\"", what, t.text));
    return false;
  }
};

struct RawPoint {
  double x = 0.0, y = 0.0, z = 0.0;
  SourceLoc loc;  ///< of the y value
};

/// Sort from the keel upward, take |y|, drop duplicates (both sides given, or repeated points).
std::vector<OffsetPoint> keel_upward(std::vector<RawPoint> pts) {
  for (auto& p : pts) p.y = std::abs(p.y);
  double z_min = pts.front().z;
  for (const auto& p : pts) z_min = std::min(z_min, p.z);
  std::stable_sort(pts.begin(), pts.end(), [z_min](const RawPoint& a, const RawPoint& b) {
    if (a.z != b.z) return a.z < b.z;
    if (a.z == z_min) return a.y < b.y;  // flat bottom: from the centre line outward
    return false;                        // elsewhere: the file's order
  });
  std::vector<OffsetPoint> out;
  constexpr double tol = 1e-9;
  for (const auto& p : pts) {
    const bool dup = std::any_of(out.begin(), out.end(), [&p](const OffsetPoint& q) {
      return std::abs(q.y - p.y) <= tol * (1.0 + std::abs(p.y)) && std::abs(q.z - p.z) <= tol * (1.0 + std::abs(p.z));
    });
    if (!dup) out.push_back(OffsetPoint{p.y, p.z, p.loc});
  }
  return out;
}

std::vector<StationCard> read_xyz(Reader& r) {
  std::vector<RawPoint> pts;
  bool ok = true;
  for (std::size_t l = 0; l < r.lines.tokens.size(); ++l) {
    const auto& t = r.lines.tokens[l];
    if (t.empty()) continue;
    if (t.size() != 3) {
      const HullToken& at = t.size() > 3 ? t[3] : t.back();
      r.error(at, fmt::format("an XYZ line holds 3 values (x [m], y [m], z [m]); got {}", t.size()));
      ok = false;
      continue;
    }
    RawPoint p;
    p.loc = t[1].loc;
    const bool okx = r.number(t[0], "x", p.x);
    const bool oky = r.number(t[1], "y", p.y);
    const bool okz = r.number(t[2], "z", p.z);
    if (okx && oky && okz)
      pts.push_back(p);
    else
      ok = false;
  }
  if (!ok) return {};
  if (pts.empty()) {
    r.diag.error(SourceLoc{r.file, 0, 0}, std::string("the XYZ hull file holds no points"));
    return {};
  }
  std::stable_sort(pts.begin(), pts.end(), [](const RawPoint& a, const RawPoint& b) { return a.x < b.x; });
  std::vector<StationCard> stations;
  constexpr double same_x = 1e-6;  // [m]
  std::size_t i = 0;
  while (i < pts.size()) {
    std::size_t j = i;
    while (j < pts.size() && pts[j].x - pts[i].x <= same_x) ++j;
    std::vector<RawPoint> group(pts.begin() + static_cast<std::ptrdiff_t>(i), pts.begin() + static_cast<std::ptrdiff_t>(j));
    // the station is located at its point that comes first in the file
    SourceLoc first = group.front().loc;
    for (const auto& p : group)
      if (p.loc.line < first.line) first = p.loc;
    StationCard st;
    st.x = pts[i].x;
    st.loc = SourceLoc{first.file, first.line, 1};
    st.points = keel_upward(std::move(group));
    stations.push_back(std::move(st));
    i = j;
  }
  return stations;
}

bool parse_flag(const std::string& s, bool& v) {
  std::string u;
  for (char ch : s) u += static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  if (u == "T" || u == "TRUE" || u == ".TRUE." || u == "Y" || u == "YES" || u == "1") {
    v = true;
    return true;
  }
  if (u == "F" || u == "FALSE" || u == ".FALSE." || u == "N" || u == "NO" || u == "0") {
    v = false;
    return true;
  }
  return false;
}

std::vector<StationCard> read_pdstrip(Reader& r, HullZ z_direction) {
  // the value tokens of the whole file in order
  std::vector<const HullToken*> toks;
  for (const auto& line : r.lines.tokens)
    for (const auto& t : line) toks.push_back(&t);
  if (toks.size() < 2) {
    r.diag.error(SourceLoc{r.file, toks.empty() ? 0 : 1, 0},
                 std::string("a PDSTRIP file starts with the number of sections and the symmetry flag"));
    return {};
  }
  const HullToken& first = *toks[0];
  if (r.lines.tokens[first.line].size() != 2) {
    const auto& l = r.lines.tokens[first.line];
    r.error(l.size() > 2 ? l[2] : l.back(),
            fmt::format("the first line holds 2 values (number of sections, symmetry flag T|F); got {}", l.size()));
    return {};
  }
  double n_sections_v = 0.0;
  if (!r.number(first, "number of sections", n_sections_v)) return {};
  if (n_sections_v < 1.0 || n_sections_v != std::floor(n_sections_v) || n_sections_v > 100000.0) {
    r.error(first, fmt::format("the number of sections must be a whole number >= 1; found {}", first.text));
    return {};
  }
  bool symmetric = true;
  if (!parse_flag(toks[1]->text, symmetric)) {
    r.error(*toks[1], fmt::format("the symmetry flag must be T or F (also Y/N, 1/0); found \"{}\"", toks[1]->text));
    return {};
  }
  (void)symmetric;  // both: |y| is taken (seastrip hulls are symmetric); kept for the file's layout
  const auto n_sections = static_cast<std::size_t>(n_sections_v);
  std::size_t k = 2;
  std::vector<StationCard> stations;
  std::vector<std::vector<RawPoint>> raw;
  bool ok = true;
  for (std::size_t s = 0; s < n_sections; ++s) {
    if (k + 1 >= toks.size()) {
      r.diag.error(SourceLoc{r.file, static_cast<int>(r.lines.text.size()), 0},
                   fmt::format("the file ends after {} of {} sections (each section: x, number of points n, "
                               "then n pairs y z)", s, n_sections));
      return {};
    }
    const HullToken& tx = *toks[k];
    const HullToken& tn = *toks[k + 1];
    StationCard st;
    st.loc = SourceLoc{tx.loc.file, tx.loc.line, tx.loc.column};
    double n_v = 0.0;
    if (!r.number(tx, "section position x", st.x) || !r.number(tn, "number of points", n_v)) return {};
    if (n_v < 1.0 || n_v != std::floor(n_v) || n_v > 100000.0) {
      r.error(tn, fmt::format("section {} (x = {}): the number of points must be a whole number >= 1; found {}", s + 1, tx.text, tn.text));
      return {};
    }
    const auto n = static_cast<std::size_t>(n_v);
    k += 2;
    std::vector<RawPoint> pts;
    for (std::size_t i = 0; i < n; ++i) {
      if (k + 1 >= toks.size()) {
        const HullToken& last = *toks.back();
        r.error(last, fmt::format("section {} (x = {}) announces {} points but the file ends after {}", s + 1, tx.text, n, i));
        return {};
      }
      RawPoint p;
      p.x = st.x;
      p.loc = toks[k]->loc;
      const bool oky = r.number(*toks[k], "half-breadth y", p.y);
      const bool okz = r.number(*toks[k + 1], "height z", p.z);
      ok = ok && oky && okz;
      pts.push_back(p);
      k += 2;
    }
    stations.push_back(std::move(st));
    raw.push_back(std::move(pts));
  }
  if (k < toks.size()) {
    r.error(*toks[k], fmt::format("unexpected \"{}\" after the last of {} sections (a wrong number of points?)", toks[k]->text, n_sections));
    return {};
  }
  if (!ok) return {};
  if (z_direction == HullZ::down) {
    double z_max = -std::numeric_limits<double>::infinity();
    for (const auto& pts : raw)
      for (const auto& p : pts) z_max = std::max(z_max, p.z);
    for (auto& pts : raw)
      for (auto& p : pts) p.z = z_max - p.z;
  }
  for (std::size_t s = 0; s < stations.size(); ++s) stations[s].points = keel_upward(std::move(raw[s]));
  return stations;
}

}  // namespace

std::vector<StationCard> import_hull(const std::string& file, const std::string& text, HullFormat format,
                                     HullZ z_direction, Diagnostics& diag) {
  const Lines lines = split(file, text);
  Reader r{file, lines, diag};
  if (format == HullFormat::xyz) {
    auto st = read_xyz(r);
    if (z_direction == HullZ::down) {
      double z_max = -std::numeric_limits<double>::infinity();
      for (const auto& s : st)
        for (const auto& p : s.points) z_max = std::max(z_max, p.z);
      for (auto& s : st) {
        std::vector<RawPoint> pts;
        for (const auto& p : s.points) pts.push_back(RawPoint{s.x, p.y, z_max - p.z, p.loc});
        s.points = keel_upward(std::move(pts));
      }
    }
    return st;
  }
  return read_pdstrip(r, z_direction);
}

}  // namespace seastrip::deck
