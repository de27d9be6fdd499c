#pragma once
// A parametric dolphin: a closed, outward-oriented triangle surface built on a regular grid of
// body sections, for the swimmer (which bends it about its stations) and `leap mesh dolphin`.
// Frame: the rostrum tip at x = 0, the fluke notch at x = L (the head points to -x), y dorsal,
// z lateral (the flukes span along z); symmetric about z = 0. Every vertex of a ring lies exactly
// in its section plane x = s, fins included, so a vertex's station is its x coordinate. The shape,
// its sources and what was changed against them: validation/dolphin_geometry/README.md.
#include <array>
#include <vector>

#include "mesh.hpp"

namespace leap::body {

// One row of validation/dolphin_geometry/dolphin_stations.csv (non-dimensional by the length L:
// station from the rostrum tip, full lateral width, full dorsoventral height), measured from the
// SGI "atlantis" dolphin; the CSV's header names the sources.
struct DolphinStation {
  double s_over_L, width_over_L, height_over_L;
};
inline constexpr std::array<DolphinStation, 6> kDolphinStations{{{0.285, 0.153, 0.140},
                                                                 {0.483, 0.172, 0.176},
                                                                 {0.665, 0.100, 0.130},
                                                                 {0.777, 0.078, 0.094},
                                                                 {0.867, 0.054, 0.061},
                                                                 {0.920, 0.034, 0.038}}};

// What the shape is built to meet (sources in the CSV's header).
struct DolphinRange {
  double lo, hi;
  bool contains(double v) const { return v >= lo && v <= hi; }
};
inline constexpr double kDolphinPaperLength = 3.0;  // m (the paper, sec. 3.1)
inline constexpr double kDolphinPaperVolume =
    0.316;  // m^3: 316 kg at 1000 kg/m^3 (the paper, sec. 3.1)
inline constexpr DolphinRange kDolphinFineness{4.5, 5.5};  // L / max diameter (Fish & Rohr 1999)
inline constexpr DolphinRange kDolphinThickestStation{0.35, 0.45};  // / L (Fish & Rohr 1999)
// Tail stock: laterally compressed (Fish & Rohr 1999); LEAP's design bound is height / width >= 1.8 over
// 0.8-0.9 L.
inline constexpr DolphinRange kDolphinTailStock{0.8, 0.9};  // / L
inline constexpr double kDolphinTailStockMinRatio = 1.8;
inline constexpr DolphinRange kDolphinFlukeSpan{0.2, 0.3};  // tip to tip / L (Fish 1998)
inline constexpr DolphinRange kDolphinFlukeAspectRatio{
    3.0, 4.0};  // span^2 / area (Fish 1998; Divkovic 2005)
inline constexpr double kDolphinFlukeMaxThickness = 0.03;  // / L (LEAP's design bound: 0.03 L or less)
inline constexpr DolphinRange kDolphinDorsalFinHeight{0.08, 0.10};  // / L (LEAP's design range)
inline constexpr DolphinRange kDolphinFlipperReach{0.12, 0.15};     // / L from the body (LEAP's design range)

struct DolphinOptions {
  double length = kDolphinPaperLength;  // m, rostrum tip to fluke notch
  int stations = 200;                   // rings of vertices
  int around = 200;                     // vertices per ring
};

// The body section of a grid row, fins excluded (an ellipse): station x, centre height, full width
// (z) and full height (y), all in metres.
struct BodySection {
  double station, centre_y, width, height;
};

struct SectionedMesh {
  TriangleMesh mesh;            // body frame, metres
  std::vector<double> station;  // per vertex: its station s in [0, L] (= its x coordinate)
  // Per vertex: its place in the (s, theta) grid. Row 0 is the rostrum apex (one vertex), rows
  // 1..stations the rings (columns 0..around-1, from the belly through +z to the back and through
  // -z); the tail cap's centre vertex lies in the last ring's plane, row `stations`. Apex and cap
  // centre: column -1.
  std::vector<int> row, column;
  std::vector<BodySection> sections;  // per row (the apex: zero width and height)
  double length = 0;
};

// Throws std::invalid_argument for a non-positive length or fewer than 16 (more than 10000)
// stations or vertices around.
SectionedMesh make_dolphin(const DolphinOptions& options = {});

// The numbers the shape is checked against, in metres (ratios non-dimensional).
struct DolphinMeasures {
  double volume = 0;              // m^3
  double fineness = 0;            // L / the largest section width or height, fins excluded
  double thickest_station = 0;    // m, where that largest width or height is
  double tail_stock_ratio = 0;    // smallest height / width over kDolphinTailStock
  double fluke_span = 0;          // m, tip to tip along z behind the fluke root
  double fluke_aspect_ratio = 0;  // span^2 / planform area behind the fluke root
  double fluke_thickness = 0;     // m, largest thickness (along y) at half the semi-span
  double dorsal_fin_height = 0;   // m, above the body section's top
  double flipper_reach = 0;       // m, beyond the body section, along the flipper's direction
};
DolphinMeasures measure_dolphin(const SectionedMesh& dolphin);

}  // namespace leap::body
