// deck/hull_import.hpp — hull offsets from files other than STATION cards (deck card HULL_FILE).
//
// Formats (manual/deck_reference.md, manual/outputs_and_exports.md):
//  * XYZ: a plain table "x y z" per line (blanks, tabs or commas; '#' or '!' starts a comment).
//    Points with equal x (within 1e-6 m) form one station; x forward of the AP, z above the base
//    line, y on the port side or on both sides (|y| is taken, duplicate points are dropped).
//  * PDSTRIP: first line "<n_sections> <symmetric>" (symmetric: T/F, Y/N, 1/0), then per section a
//    line "<x> <n>" followed by n pairs "y z" (on as many lines as wanted). z positive upward
//    (Z_UP, above the base line) or downward (Z_DOWN: z_base = z_max - z, so the deepest point of
//    the file lies on the base line).
// In both formats the points of a station are sorted from the keel upward (by z; points at the
// lowest z by increasing |y|) and the stations by x. Every StationCard and OffsetPoint carries a
// SourceLoc into the hull file, so later checks of meaning point at the file's line and column.
#pragma once

#include <string>
#include <vector>

#include "core/diagnostics.hpp"
#include "deck/deck.hpp"

namespace seastrip::deck {

enum class HullFormat { xyz, pdstrip };
enum class HullZ { up, down };

/// Stations read from `text` (the file's contents; `file` names it in diagnostics). Problems go
/// to diag as errors located in the file; the result is meaningful only without errors.
std::vector<StationCard> import_hull(const std::string& file, const std::string& text, HullFormat format,
                                     HullZ z_direction, Diagnostics& diag);

}  // namespace seastrip::deck
