// deck/hull_import.hpp — hull offsets from files other than STATION cards (deck card HULL_FILE).
//
// Formats (manual/deck_reference.md, manual/outputs_and_exports.md):
//  * XYZ: a plain table "x y z" per line (blanks, tabs or commas; '#' or '!' starts a comment).
//    Points with equal x (within 1e-6 m) form one station; x forward of the AP, z above the base
//    line, y on the port side or on both sides (|y| is taken, duplicate points are dropped).
//  * PDSTRIP: PDStrip's own section offset file, read as PDStrip reads it (list-directed): a first
//    record "nse sym tg" (number of sections, symmetry flag T/F, reference draught), then per
//    section a record "x nof ngap [gap(1..ngap)]", the nof y values and the nof z values (records may
//    span lines). PDStrip's input axes: x forward, y to port, z upward; the deepest point of the file
//    is put on the base line. sym = T: half sections from y = 0 up to the waterline on port; sym = F:
//    full sections from the waterline on starboard to the waterline on port, of which the port half
//    is used. ngap > 0 (sections of several parts) is refused. x_deck = x + x_shift, by default the
//    aftmost section at the AP.
// XYZ stations are sorted from the keel upward (by z; points at the lowest z by increasing |y|) and
// by x; a PDSTRIP section keeps the file's contour order. Every StationCard and OffsetPoint carries a
// SourceLoc into the hull file, so later checks of meaning point at the file's line and column.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/diagnostics.hpp"
#include "deck/deck.hpp"

namespace seastrip::deck {

enum class HullFormat { xyz, pdstrip };
enum class HullZ { up, down };

struct HullImportOptions {
  HullZ z = HullZ::up;            ///< XYZ only (PDStrip's z is upward)
  std::optional<double> x_shift;  ///< [m] added to the file's x; unset: XYZ 0, PDSTRIP -x of the aftmost section
};

/// Stations read from `text` (the file's contents; `file` names it in diagnostics). Problems go
/// to diag as errors located in the file; the result is meaningful only without errors.
std::vector<StationCard> import_hull(const std::string& file, const std::string& text, HullFormat format,
                                     const HullImportOptions& options, Diagnostics& diag);

}  // namespace seastrip::deck
