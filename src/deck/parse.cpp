// deck/parse.cpp — cards -> Deck (phase 1), then cross-card checks of meaning (phase 2).
#include "deck/parse.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "deck/keywords.hpp"

namespace seastrip::deck {

namespace {

int width(const std::string& s) { return static_cast<int>(std::max<std::size_t>(1, s.size())); }

void dispatch(const Card& card, ParseContext& c) {
  const KeywordSpec* spec = find_keyword(card.name);
  if (spec == nullptr) {
    const std::string hint = suggest_keyword(card.name);
    c.diag.error(card.keyword.loc,
                 hint.empty() ? fmt::format("unknown keyword \"{}\"", card.keyword.text)
                              : fmt::format("unknown keyword \"{}\"; did you mean \"{}\"?", card.keyword.text, hint),
                 c.cards.text_of(card.keyword), width(card.keyword.text));
    return;
  }
  if (spec->handler == nullptr) {
    c.diag.error(card.keyword.loc,
                 fmt::format("keyword {} is reserved for {} and not supported by this version of seastrip",
                             spec->name, spec->chapter),
                 c.cards.text_of(card.keyword), width(card.keyword.text));
    return;
  }
  if (!spec->repeatable) {
    auto it = c.first_seen.find(card.name);
    if (it != c.first_seen.end()) {
      c.diag.error(card.keyword.loc, fmt::format("{} is given twice; it may appear only once", spec->name),
                   c.cards.text_of(card.keyword), width(card.keyword.text));
      c.diag.note(it->second, fmt::format("{} was first given here", spec->name));
      return;
    }
  }
  spec->handler(card, c);
  c.first_seen.emplace(card.name, card.keyword.loc);
}

void require(ParseContext& c, const Given<double>& v, const char* keyword, const char* what) {
  if (!v.given && c.first_seen.find(keyword) == c.first_seen.end())
    c.diag.error(SourceLoc{c.deck.path, 0, 0}, fmt::format("missing card {} ({})", keyword, what));
}

Deck finish(Deck deck, const CardSet& cards, Diagnostics& diag) {
  ParseContext c{deck, diag, cards, {}};
  for (const Card& card : cards.cards) dispatch(card, c);
  if (cards.cards.empty()) return deck;
  require(c, deck.lpp, "LPP", "length between perpendiculars [m]");
  require(c, deck.breadth, "BREADTH", "moulded breadth [m]");
  require(c, deck.draught, "DRAUGHT", "draught [m]");
  if (!deck.kg.given && !deck.gm.given && c.first_seen.count("KG") == 0 && c.first_seen.count("GM") == 0)
    diag.error(SourceLoc{deck.path, 0, 0}, "missing card KG (height of G above the base line [m]) or GM");
  if (deck.kg.given && deck.gm.given) {
    diag.error(deck.gm.loc, "KG and GM both given; give one (GM is converted to KG = KM_T - GM)",
               "", 0);
    diag.note(deck.kg.loc, "KG was given here");
  }
  if (diag.n_errors() == 0) validate(deck, cards, diag);
  return deck;
}

}  // namespace

Deck read_deck(const std::string& path, Diagnostics& diag) {
  CardSet cards = read_cards(path, diag);
  Deck deck;
  deck.path = path;
  deck.lines = cards.main_lines;
  return finish(std::move(deck), cards, diag);
}

Deck read_deck_from_text(const std::string& name, const std::string& text, Diagnostics& diag) {
  CardSet cards = read_cards_from_text(name, text, diag);
  Deck deck;
  deck.path = name;
  deck.lines = cards.main_lines;
  return finish(std::move(deck), cards, diag);
}

// ---- phase 2: meaning ----------------------------------------------------------------------

void validate(const Deck& deck, const CardSet& cards, Diagnostics& diag) {
  // Errors of meaning show the card they point at, like errors of syntax.
  struct Sink {
    const CardSet& cards;
    Diagnostics& diag;
    void error(const SourceLoc& at, std::string msg) {
      diag.error(at, std::move(msg), cards.text_at(at), cards.token_width_at(at));
    }
    void warning(const SourceLoc& at, std::string msg) {
      diag.warning(at, std::move(msg), cards.text_at(at), cards.token_width_at(at));
    }
    void note(const SourceLoc& at, std::string msg) { diag.note(at, std::move(msg)); }
  } out{cards, diag};
  const double T = deck.draught.value;
  const double L = deck.lpp.value;
  if (deck.stations.size() < 3) {
    out.error(deck.stations.empty() ? SourceLoc{deck.path, 0, 0} : deck.stations.back().loc,
               fmt::format("the hull needs at least 3 STATION cards; got {}", deck.stations.size()));
  }
  for (std::size_t i = 0; i < deck.stations.size(); ++i) {
    const StationCard& s = deck.stations[i];
    if (i > 0 && !(s.x > deck.stations[i - 1].x)) {
      out.error(s.loc, fmt::format("stations must be given in increasing x: station {} at x = {} m is not "
                                    "forward of station {} at x = {} m",
                                    i + 1, s.x, i, deck.stations[i - 1].x));
      out.note(deck.stations[i - 1].loc, fmt::format("station {} is here", i));
    }
    double lowest = s.points.front().z;
    for (std::size_t k = 0; k < s.points.size(); ++k) {
      const OffsetPoint& p = s.points[k];
      lowest = std::min(lowest, p.z);
      if (k > 0 && p.z < s.points[k - 1].z) {
        out.error(p.loc, fmt::format("station {} (x = {} m): offsets must go from the keel upwards; "
                                      "point {} at z = {} m is below point {} at z = {} m (a section that "
                                      "crosses itself?)",
                                      i + 1, s.x, k + 1, p.z, k, s.points[k - 1].z));
      }
      if (deck.depth.given && p.z > deck.depth.value * (1.0 + 1e-9)) {
        out.error(p.loc, fmt::format("station {} (x = {} m): offset point {} at z = {} m is above the deck "
                                      "(DEPTH D = {} m)",
                                      i + 1, s.x, k + 1, p.z, deck.depth.value));
        out.note(deck.depth.loc, "DEPTH was set here");
      }
    }
    if (lowest < T && s.points.back().z < T) {
      out.error(s.points.back().loc,
                fmt::format("station {} (x = {} m): its offsets end at z = {} m, below the waterline z = T = {} m; "
                            "give points up to the waterline or the deck",
                            i + 1, s.x, s.points.back().z, T));
    }
    if (lowest >= T) {
      out.error(s.loc, fmt::format("station {} (x = {} m) has no wet part: its lowest offset is at z = {} m, "
                                    "at or above the waterline z = T = {} m",
                                    i + 1, s.x, lowest, T));
    }
  }
  if (!deck.stations.empty()) {
    const double span = deck.stations.back().x - deck.stations.front().x;
    if (span < 0.5 * L || deck.stations.front().x < -0.2 * L || deck.stations.back().x > 1.2 * L)
      out.warning(deck.stations.front().loc,
                   fmt::format("stations span x = {} .. {} m, which does not look like 0 .. L_pp = {} m; "
                               "x is measured forward of the aft perpendicular",
                               deck.stations.front().x, deck.stations.back().x, L));
  }
  if (deck.depth.given && deck.depth.value <= T) {
    out.error(deck.depth.loc, fmt::format("DEPTH D = {} m must exceed the draught T = {} m", deck.depth.value, T));
    out.note(deck.draught.loc, "DRAUGHT was set here");
  }
  if (deck.kg.given && deck.depth.given && deck.kg.value > deck.depth.value)
    out.warning(deck.kg.loc, fmt::format("KG = {} m is above the deck (D = {} m)", deck.kg.value, deck.depth.value));
  if (deck.water_depth.given && std::isfinite(deck.water_depth.value)) {
    const double h = deck.water_depth.value;
    if (h <= T) {
      out.error(deck.water_depth.loc,
                 fmt::format("WATER_DEPTH h = {} m must exceed the draught T = {} m", h, T));
      out.note(deck.draught.loc, "DRAUGHT was set here");
    } else if (h < 1.4 * T) {
      out.warning(deck.water_depth.loc,
                   fmt::format("WATER_DEPTH h = {} m leaves a keel clearance of {:.0f} % of the draught; the "
                               "method (deep-water 2-D coefficients) is meant for 40-50 % or more",
                               h, 100.0 * (h - T) / T));
    }
  }
  if (deck.gyradii.given) {
    const auto& k = deck.gyradii.value;
    if (k[0] > deck.breadth.value || k[1] > L || k[2] > L)
      out.warning(deck.gyradii.loc,
                   fmt::format("radii of gyration ({}, {}, {}) m look large for B = {} m, L_pp = {} m", k[0], k[1],
                               k[2], deck.breadth.value, L));
  }
}

}  // namespace seastrip::deck
