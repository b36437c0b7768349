// deck/hull_import.cpp — XYZ point tables and PDStrip section offset files -> StationCard values.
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
  std::vector<std::string> text;               ///< every line, line ends removed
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
      while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != ',' && line[j] != '#' && line[j] != '!')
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
    if (okx && oky && okz) pts.push_back(p);
    else ok = false;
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
    std::vector<RawPoint> group(pts.begin() + static_cast<std::ptrdiff_t>(i),
                                pts.begin() + static_cast<std::ptrdiff_t>(j));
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

/// Fortran list-directed input as PDStrip's reader sees it (READ(9,*)): values separated by blanks,
/// tabs or commas, "r*c" for r copies of c; each READ statement starts at a new record (line) and
/// reads as many lines as it needs, and what is left of its last line is skipped.
struct ListDirected {
  explicit ListDirected(Reader& reader) : r(reader) {}
  Reader& r;
  std::size_t line = 0;         ///< current record
  std::size_t tok = 0;          ///< next token on it
  std::size_t repeat_left = 0;  ///< copies still to hand out of an "r*c" token
  HullToken repeated;
  const HullToken* last = nullptr;  ///< the last token handed out
  bool left_over_warned = false;

  /// The next value of the current statement, or nullptr at the end of the file.
  const HullToken* next() {
    if (repeat_left > 0) {
      --repeat_left;
      return last = &repeated;
    }
    while (line < r.lines.tokens.size() && tok >= r.lines.tokens[line].size()) {
      ++line;
      tok = 0;
    }
    if (line >= r.lines.tokens.size()) return nullptr;
    const HullToken& t = r.lines.tokens[line][tok++];
    const auto star = t.text.find('*');
    if (star != std::string::npos && star > 0 &&
        std::all_of(t.text.begin(), t.text.begin() + static_cast<std::ptrdiff_t>(star),
                    [](char ch) { return std::isdigit(static_cast<unsigned char>(ch)) != 0; })) {
      const std::size_t n = std::stoul(t.text.substr(0, std::min<std::size_t>(star, 9)));
      if (n >= 1 && star + 1 < t.text.size()) {  // "r*c"; "r*" (null values) is left to the number check
        repeated = t;
        repeated.text = t.text.substr(star + 1);
        repeat_left = n - 1;
        return last = &repeated;
      }
    }
    return last = &t;
  }
  /// End of a READ statement: the rest of its last line is skipped (as Fortran does); a warning
  /// names the first value skipped, once per file.
  void end_statement() {
    if (repeat_left > 0 || (line < r.lines.tokens.size() && tok > 0 && tok < r.lines.tokens[line].size())) {
      if (!left_over_warned) {
        const HullToken& t = repeat_left > 0 ? repeated : r.lines.tokens[line][tok];
        r.diag.warning(t.loc,
                       fmt::format("\"{}\" and the rest of this line are skipped: PDStrip's reader starts every "
                                   "record (the first line, each section's header, its y and z lists) on a new "
                                   "line",
                                   t.text),
                       r.lines.text[t.line], static_cast<int>(std::max<std::size_t>(1, t.text.size())));
        left_over_warned = true;
      }
    }
    repeat_left = 0;
    if (line < r.lines.tokens.size() && tok > 0) {
      ++line;
      tok = 0;
    }
  }
};

/// A Fortran REAL: also with a D exponent (1.5D0).
bool fortran_real(const HullToken& t, double& v) {
  std::string s = t.text;
  for (char& ch : s)
    if (ch == 'd' || ch == 'D') ch = 'e';
  return parse_number(s, v) && std::isfinite(v);
}

/// A Fortran LOGICAL as list-directed input takes it: an optional '.', then T or F, then anything.
bool fortran_logical(const std::string& s, bool& v) {
  std::size_t i = s.empty() || s[0] != '.' ? 0 : 1;
  if (i >= s.size()) return false;
  const char ch = static_cast<char>(std::toupper(static_cast<unsigned char>(s[i])));
  if (ch != 'T' && ch != 'F') return false;
  v = ch == 'T';
  return true;
}

/// Distance from point (y, z) to the polyline pts [m].
double distance_to_polyline(double y, double z, const std::vector<RawPoint>& pts) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    const double ay = pts[i].y, az = pts[i].z, by = pts[i + 1].y, bz = pts[i + 1].z;
    const double dy = by - ay, dz = bz - az, len2 = dy * dy + dz * dz;
    const double t = len2 > 0.0 ? std::clamp(((y - ay) * dy + (z - az) * dz) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, std::hypot(y - (ay + t * dy), z - (az + t * dz)));
  }
  if (pts.size() == 1) best = std::hypot(y - pts[0].y, z - pts[0].z);
  return best;
}

/// PDStrip's section offset file (PDStrip manual, "Input data contained in the section offset
/// file"; pdstrip.f90, the reading of unit 9), read as PDStrip reads it:
///   record 1:            nse sym tg       number of sections, symmetry flag (T/F), reference draught
///   then per section:    x nof ngap [gap(1..ngap)]
///                        y(1..nof)        all y values of the section
///                        z(1..nof)        then all z values (this record follows the y values directly)
/// in PDStrip's input axes: x forward, y to port, z upward, origin K anywhere (PDStrip recommends the
/// keel at the midship section). sym = T: half sections from the centre line (y(1) = 0) up to the
/// waterline on port; sym = F: full sections from the waterline on starboard round the keel to the
/// waterline on port. seastrip's hulls are symmetric: of a full section the port half is taken
/// (from its centre-line crossing) and a warning names a section whose halves differ.
/// x_deck = x + x_shift (default: the aftmost section at the AP); z_deck = z - z_min (the deepest
/// point on the base line).
std::vector<StationCard> read_pdstrip(Reader& r, const HullImportOptions& options) {
  ListDirected in(r);
  auto at_end = [&](const std::string& what) {
    const int l = static_cast<int>(r.lines.text.size());
    r.diag.error(SourceLoc{r.file, in.last != nullptr ? in.last->loc.line : l, 0},
                 fmt::format("the PDSTRIP file ends where {} was expected", what));
  };
  auto integer = [&](const HullToken& t, const char* what, double lo, double hi, double& v) {
    if (!fortran_real(t, v) || v != std::floor(v) || t.text.find_first_of(".eEdD") != std::string::npos) {
      r.error(t, fmt::format("{} must be a whole number; found \"{}\"", what, t.text));
      return false;
    }
    if (v < lo || v > hi) {
      r.error(t, fmt::format("{} must be {} to {}; found {}", what, lo, hi, t.text));
      return false;
    }
    return true;
  };
  // record 1: nse sym tg
  const HullToken* t_nse = in.next();
  const HullToken* t_sym = t_nse != nullptr ? in.next() : nullptr;
  const HullToken* t_tg = t_sym != nullptr ? in.next() : nullptr;
  if (t_tg == nullptr) {
    at_end("the first record \"nse sym tg\" (number of sections, symmetry flag T|F, reference draught [m])");
    return {};
  }
  double nse_v = 0.0, tg = 0.0;
  bool sym = true;
  // limits: 10 times PDStrip's own (nsemax = 100, nofmax = 240), so that a small file with repeat
  // counts cannot ask for billions of values
  if (!integer(*t_nse, "the number of sections nse", 1, 1000, nse_v)) return {};
  if (!fortran_logical(t_sym->text, sym)) {
    r.error(*t_sym, fmt::format("the symmetry flag sym must be a Fortran logical, T or F (.TRUE. or .FALSE.); "
                                "found \"{}\"",
                                t_sym->text));
    return {};
  }
  if (!fortran_real(*t_tg, tg)) {
    r.error(*t_tg, fmt::format("the reference draught tg must be a number [m]; found \"{}\" (the first record "
                               "is \"nse sym tg\")",
                               t_tg->text));
    return {};
  }
  if (!(tg > 0.0)) {
    r.error(*t_tg, fmt::format("the reference draught tg must be > 0 m; found {} (the first record is "
                               "\"nse sym tg\")",
                               t_tg->text));
    return {};
  }
  in.end_statement();
  const auto n_sections = static_cast<std::size_t>(nse_v);
  std::vector<StationCard> stations;
  std::vector<std::vector<RawPoint>> raw;
  for (std::size_t s = 0; s < n_sections; ++s) {
    const std::string which = fmt::format("section {} of {}", s + 1, n_sections);
    // x nof ngap gap(1..ngap)
    const HullToken* tx = in.next();
    const HullToken* tn = tx != nullptr ? in.next() : nullptr;
    const HullToken* tgap = tn != nullptr ? in.next() : nullptr;
    if (tgap == nullptr) {
      at_end(fmt::format("the header \"x nof ngap\" of {}", which));
      return {};
    }
    StationCard st;
    st.loc = tx->loc;
    double nof_v = 0.0, ngap_v = 0.0;
    if (!fortran_real(*tx, st.x)) {
      r.error(*tx, fmt::format("{}: the section position x must be a number [m]; found \"{}\"", which, tx->text));
      return {};
    }
    if (!integer(*tn, fmt::format("{}: the number of offset points nof", which).c_str(), 2, 2400, nof_v) ||
        !integer(*tgap, fmt::format("{}: the number of gaps ngap", which).c_str(), 0, 2400, ngap_v))
      return {};
    for (std::size_t g = 0; g < static_cast<std::size_t>(ngap_v); ++g)
      if (in.next() == nullptr) {
        at_end(fmt::format("gap {} of {}", g + 1, which));
        return {};
      }
    if (ngap_v > 0) {
      r.error(*tgap, fmt::format("{} (x = {}): ngap = {}: sections of several separate parts (gaps in the contour) "
                                 "are not supported by strip theory with one contour per section",
                                 which, tx->text, tgap->text));
      return {};
    }
    in.end_statement();
    // y(1..nof), z(1..nof)
    const auto nof = static_cast<std::size_t>(nof_v);
    std::vector<RawPoint> pts(nof);
    bool ok = true;
    for (std::size_t i = 0; i < 2 * nof; ++i) {
      const HullToken* t = in.next();
      if (t == nullptr) {
        at_end(fmt::format("{}({}) of {} (x = {}; nof = {}: {} y values, then {} z values)", i < nof ? "y" : "z",
                           i % nof + 1, which, tx->text, nof, nof, nof));
        return {};
      }
      double v = 0.0;
      if (!fortran_real(*t, v)) {
        r.error(*t, fmt::format("{} (x = {}): {}({}) must be a number [m]; found \"{}\"", which, tx->text,
                                i < nof ? "y" : "z", i % nof + 1, t->text));
        ok = false;
        continue;
      }
      RawPoint& p = pts[i % nof];
      p.x = st.x;
      if (i < nof) {
        p.y = v;
        p.loc = t->loc;
      } else {
        p.z = v;
      }
    }
    in.end_statement();
    if (!ok) return {};
    if (sym) {
      if (pts.front().y != 0.0) {
        r.error(*tx, fmt::format("{} (x = {}): sym = T (half sections): the first point must lie on the centre "
                                 "line, y(1) = 0; found y(1) = {}",
                                 which, tx->text, pts.front().y));
        return {};
      }
      for (const auto& p : pts)
        if (p.y < 0.0) {
          r.diag.error(p.loc, fmt::format("{} (x = {}): sym = T (half sections on port): y must be >= 0; found {}",
                                          which, tx->text, p.y));
          return {};
        }
    } else {
      // full section, starboard (y < 0) to port (y > 0): the port half from the centre-line crossing
      std::size_t last_starboard = nof;
      for (std::size_t i = 0; i < nof; ++i)
        if (pts[i].y < 0.0) last_starboard = i;
      if (last_starboard == nof || last_starboard + 1 == nof || pts.front().y >= 0.0 || pts.back().y <= 0.0) {
        r.error(*tx, fmt::format("{} (x = {}): sym = F (full sections): the points run from the waterline on "
                                 "starboard (y < 0) round the keel to the waterline on port (y > 0); found y(1) = "
                                 "{}, y({}) = {}",
                                 which, tx->text, pts.front().y, nof, pts.back().y));
        return {};
      }
      std::vector<RawPoint> port(pts.begin() + static_cast<std::ptrdiff_t>(last_starboard + 1), pts.end());
      const RawPoint& a = pts[last_starboard];
      const RawPoint& b = port.front();
      if (b.y > 0.0) {  // no point on the centre line: the crossing, interpolated
        RawPoint c = b;
        c.y = 0.0;
        c.z = a.z + (b.z - a.z) * (0.0 - a.y) / (b.y - a.y);
        port.insert(port.begin(), c);
      }
      std::vector<RawPoint> starboard(pts.begin(), pts.begin() + static_cast<std::ptrdiff_t>(last_starboard + 1));
      double half_breadth = 0.0, worst = 0.0;
      for (const auto& p : port) half_breadth = std::max(half_breadth, p.y);
      for (const auto& p : starboard) worst = std::max(worst, distance_to_polyline(-p.y, p.z, port));
      // 0.5 % of the half-breadth, at least 1 mm: differences of drawing accuracy pass silently
      if (worst > std::max(1e-3, 5e-3 * half_breadth))
        r.diag.warning(tx->loc,
                       fmt::format("{} (x = {}): the starboard half differs from the port half by up to "
                                   "{:.3g} m; seastrip's hulls are symmetric: the port half is used",
                                   which, tx->text, worst),
                       r.lines.text[tx->line], static_cast<int>(tx->text.size()));
      pts = std::move(port);
    }
    stations.push_back(std::move(st));
    raw.push_back(std::move(pts));
  }
  if (const HullToken* extra = in.next(); extra != nullptr)
    r.diag.warning(extra->loc,
                   fmt::format("\"{}\" and what follows the last of the {} sections is not read (PDStrip does not "
                               "read it either; is nse right?)",
                               extra->text, n_sections),
                   r.lines.text[extra->line], static_cast<int>(extra->text.size()));
  // x: the deck's x is forward of the AP; PDStrip's origin is anywhere along the ship
  double x_shift = 0.0;
  if (options.x_shift) {
    x_shift = *options.x_shift;
  } else {
    double x_aft = stations.front().x;
    for (const auto& st : stations) x_aft = std::min(x_aft, st.x);
    x_shift = -x_aft;
  }
  // z: PDStrip's z is upward from K, which it recommends at the keel; the deepest point of the file is
  // put on the base line (for K at the keel of an even-keel hull: z unchanged)
  double z_min = std::numeric_limits<double>::infinity();
  for (const auto& pts : raw)
    for (const auto& p : pts) z_min = std::min(z_min, p.z);
  for (auto& pts : raw)
    for (auto& p : pts) p.z -= z_min;
  for (std::size_t s = 0; s < stations.size(); ++s) {
    stations[s].x += x_shift;
    // the file's order is the contour's order (keel to waterline); only repeated points are dropped
    std::vector<OffsetPoint> out;
    for (const auto& p : raw[s]) {
      if (!out.empty() && std::abs(out.back().y - p.y) <= 1e-9 * (1.0 + std::abs(p.y)) &&
          std::abs(out.back().z - p.z) <= 1e-9 * (1.0 + std::abs(p.z)))
        continue;
      out.push_back(OffsetPoint{p.y, p.z, p.loc});
    }
    stations[s].points = std::move(out);
  }
  return stations;
}

}  // namespace

std::vector<StationCard> import_hull(const std::string& file, const std::string& text, HullFormat format,
                                     const HullImportOptions& options, Diagnostics& diag) {
  const Lines lines = split(file, text);
  Reader r{file, lines, diag};
  if (format == HullFormat::xyz) {
    auto st = read_xyz(r);
    if (options.x_shift)
      for (auto& s : st) s.x += *options.x_shift;
    if (options.z == HullZ::down) {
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
  return read_pdstrip(r, options);
}

}  // namespace seastrip::deck
