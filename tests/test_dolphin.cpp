// The parametric dolphin (body/dolphin.hpp): a closed, outward, one-piece surface; its shape
// targets (the paper's mass, Fish & Rohr 1999, Fish 1998); its station table against
// validation/dolphin_geometry/dolphin_stations.csv; every vertex in its section plane x = s and the
// body mirror-symmetric; simple sections, and the signed distance's sign against a ray-parity
// inside test (no self-intersection); the binary STL round trip and `leap mesh dolphin`; the
// volume's L^3 scaling.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "body/dolphin.hpp"
#include "body/mesh.hpp"
#include "drivers/mesh_info.hpp"

namespace lb = leap::body;
using lb::Vec3;

namespace {

// The default dolphin (L = 3 m, 200 x 200), built once for all tests.
const lb::SectionedMesh& dolphin() {
  static const lb::SectionedMesh d = lb::make_dolphin();
  return d;
}

const lb::DolphinMeasures& measures() {
  static const lb::DolphinMeasures m = lb::measure_dolphin(dolphin());
  return m;
}

// Crossings of the ray p + lambda (1, 0, 0), lambda > 0, with the surface: odd inside. Independent
// of MeshShape's closest-feature pseudonormals. A random point's ray meets an edge with probability
// 0.
bool inside_by_x_ray_parity(const lb::TriangleMesh& m, const Vec3& p) {
  int crossings = 0;
  for (const auto& f : m.faces) {
    const Vec3 &a = m.vertices[std::size_t(f[0])], &b = m.vertices[std::size_t(f[1])],
               &c = m.vertices[std::size_t(f[2])];
    if (p.y() < std::min({a.y(), b.y(), c.y()}) || p.y() > std::max({a.y(), b.y(), c.y()}) ||
        p.z() < std::min({a.z(), b.z(), c.z()}) || p.z() > std::max({a.z(), b.z(), c.z()}))
      continue;
    // Signed areas in the y-z plane: p inside the projected triangle when all share a sign.
    const auto area = [&](const Vec3& u, const Vec3& v) {
      return (u.y() - p.y()) * (v.z() - p.z()) - (u.z() - p.z()) * (v.y() - p.y());
    };
    const double wa = area(b, c), wb = area(c, a), wc = area(a, b);
    if (!((wa > 0 && wb > 0 && wc > 0) || (wa < 0 && wb < 0 && wc < 0))) continue;
    const double x = (wa * a.x() + wb * b.x() + wc * c.x()) / (wa + wb + wc);
    if (x > p.x()) ++crossings;
  }
  return crossings % 2 == 1;
}

// Whether segments pq and rs cross at a point interior to both.
bool segments_cross(const Vec3& p, const Vec3& q, const Vec3& r, const Vec3& s) {
  const auto side = [](const Vec3& a, const Vec3& b, const Vec3& c) {
    return (b.y() - a.y()) * (c.z() - a.z()) - (b.z() - a.z()) * (c.y() - a.y());
  };
  return side(p, q, r) * side(p, q, s) < 0 && side(r, s, p) * side(r, s, q) < 0;
}

}  // namespace

TEST(DolphinMesh, ClosedOrientedOutwardOneComponent) {
  lb::TriangleMesh m = dolphin().mesh;
  const lb::MeshTopology t = lb::mesh_topology(m);
  EXPECT_TRUE(t.watertight());
  EXPECT_TRUE(t.oriented());
  EXPECT_EQ(t.degenerate_faces, 0);
  EXPECT_EQ(t.components, 1);
  EXPECT_EQ(t.euler_characteristic(), 2);  // a sphere's: no handles
  const lb::DolphinOptions o;
  EXPECT_EQ(t.vertices, o.stations * o.around + 2);  // rings, the rostrum apex, the cap centre
  EXPECT_EQ(t.faces, 2 * o.stations * o.around);
  std::string note;
  EXPECT_NO_THROW(lb::require_closed(m, "dolphin", &note));
  EXPECT_TRUE(note.empty()) << "faces were inward: " << note;
}

TEST(DolphinMesh, ClosedOnCoarseAndOddGrids) {
  for (const auto& [stations, around] : {std::pair{16, 16}, {16, 17}, {50, 33}, {301, 121}}) {
    const lb::MeshTopology t = lb::mesh_topology(lb::make_dolphin({3.0, stations, around}).mesh);
    EXPECT_TRUE(t.watertight() && t.oriented()) << stations << " x " << around;
    EXPECT_EQ(t.degenerate_faces, 0) << stations << " x " << around;
    EXPECT_EQ(t.euler_characteristic(), 2) << stations << " x " << around;
  }
}

TEST(DolphinMesh, VolumeMatchesThePaperMass) {
  // 316 kg at 1000 kg/m^3 for L = 3 m (the paper, sec. 3.1); within 3%, the project's tolerance for the generated shape.
  constexpr double tolerance = 0.03;
  EXPECT_NEAR(measures().volume, lb::kDolphinPaperVolume, tolerance * lb::kDolphinPaperVolume);
}

TEST(DolphinMesh, FinenessAndThickestSectionAsFishAndRohr) {
  // L / max diameter 4.5-5.5, the thickest section at 0.35-0.45 L (Fish & Rohr 1999).
  EXPECT_TRUE(lb::kDolphinFineness.contains(measures().fineness)) << measures().fineness;
  const double thickest = measures().thickest_station / dolphin().length;
  EXPECT_TRUE(lb::kDolphinThickestStation.contains(thickest)) << thickest;
}

TEST(DolphinMesh, TailStockIsLaterallyCompressed) {
  // Height / width over 0.8-0.9 L at least 1.8 (Fish & Rohr 1999: compressed; LEAP's design bound).
  EXPECT_GE(measures().tail_stock_ratio, lb::kDolphinTailStockMinRatio);
}

TEST(DolphinMesh, FlukesSpanAQuarterOfTheLengthThinAndSweptBack) {
  const double L = dolphin().length;
  // Span 0.2-0.3 L and aspect ratio 3-4 (Fish 1998); thin (LEAP's design bound: at most 0.03 L).
  EXPECT_TRUE(lb::kDolphinFlukeSpan.contains(measures().fluke_span / L))
      << measures().fluke_span / L;
  EXPECT_TRUE(lb::kDolphinFlukeAspectRatio.contains(measures().fluke_aspect_ratio))
      << measures().fluke_aspect_ratio;
  EXPECT_LE(measures().fluke_thickness / L, lb::kDolphinFlukeMaxThickness);
  // Swept back: behind the tail stock the lateral extent grows monotonically to the notch.
  std::vector<double> extent(dolphin().sections.size(), 0.0);
  for (std::size_t v = 0; v < dolphin().mesh.vertices.size(); ++v) {
    double& e = extent[std::size_t(dolphin().row[v])];
    e = std::max(e, dolphin().mesh.vertices[v].z());
  }
  for (std::size_t i = 1; i < extent.size(); ++i) {
    if (dolphin().sections[i - 1].station > lb::kDolphinTailStock.hi * L) {
      EXPECT_GE(extent[i], extent[i - 1]) << "row " << i;
    }
  }
  EXPECT_NEAR(2 * extent.back(), measures().fluke_span, 1e-12);  // the tips at the notch
}

TEST(DolphinMesh, FinsHaveTheirDesignedSize) {
  const double L = dolphin().length;
  EXPECT_TRUE(lb::kDolphinDorsalFinHeight.contains(measures().dorsal_fin_height / L))
      << measures().dorsal_fin_height;
  EXPECT_TRUE(lb::kDolphinFlipperReach.contains(measures().flipper_reach / L))
      << measures().flipper_reach;
}

TEST(DolphinMesh, EveryVertexLiesInItsSectionPlaneAndTheBodyIsSymmetric) {
  const lb::SectionedMesh& d = dolphin();
  const lb::DolphinOptions o;
  const std::size_t n = d.mesh.vertices.size();
  ASSERT_EQ(d.station.size(), n);
  ASSERT_EQ(d.row.size(), n);
  ASSERT_EQ(d.column.size(), n);
  ASSERT_EQ(d.sections.size(), std::size_t(o.stations) + 1);
  int centres = 0;
  // Per row, the vertex of each column, to find mirror images.
  std::vector<std::vector<int>> grid(d.sections.size(),
                                     std::vector<int>(std::size_t(o.around), -1));
  for (std::size_t v = 0; v < n; ++v) {
    const Vec3& p = d.mesh.vertices[v];
    EXPECT_NEAR(d.station[v], p.x(), 1e-12);
    EXPECT_GE(d.station[v], 0.0);
    EXPECT_LE(d.station[v], d.length);
    ASSERT_GE(d.row[v], 0);
    ASSERT_LE(d.row[v], o.stations);
    EXPECT_EQ(d.station[v], d.sections[std::size_t(d.row[v])].station);
    if (d.column[v] < 0) {
      ++centres;
      EXPECT_EQ(p.z(), 0.0);
      continue;
    }
    ASSERT_LT(d.column[v], o.around);
    grid[std::size_t(d.row[v])][std::size_t(d.column[v])] = int(v);
  }
  EXPECT_EQ(centres, 2);  // the rostrum apex and the tail cap's centre
  EXPECT_EQ(d.station[0], 0.0);
  // Mirror images: column j and around - j at the same station and height, z of opposite sign.
  for (std::size_t i = 1; i < grid.size(); ++i)
    for (int j = 0; j < o.around; ++j) {
      const Vec3 &p = d.mesh.vertices[std::size_t(grid[i][std::size_t(j)])],
                 &q = d.mesh.vertices[std::size_t(grid[i][std::size_t((o.around - j) % o.around)])];
      EXPECT_EQ(p.y(), q.y());
      EXPECT_EQ(p.z(), -q.z());
    }
}

TEST(DolphinMesh, StationTableEqualsTheCsv) {
  const std::string file =
      std::string(LEAP_TEST_DATA) + "/../../validation/dolphin_geometry/dolphin_stations.csv";
  std::ifstream in(file);
  ASSERT_TRUE(in) << file;
  std::vector<std::array<double, 3>> rows;
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header) {  // the column names
      EXPECT_EQ(line, "s_over_L,width_over_L,height_over_L");
      header = false;
      continue;
    }
    std::array<double, 3> r{};
    char comma = 0;
    std::istringstream row(line);
    row >> r[0] >> comma >> r[1] >> comma >> r[2];
    ASSERT_TRUE(row) << line;
    rows.push_back(r);
  }
  ASSERT_EQ(rows.size(), lb::kDolphinStations.size());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    EXPECT_EQ(rows[k][0], lb::kDolphinStations[k].s_over_L) << "row " << k;
    EXPECT_EQ(rows[k][1], lb::kDolphinStations[k].width_over_L) << "row " << k;
    EXPECT_EQ(rows[k][2], lb::kDolphinStations[k].height_over_L) << "row " << k;
  }
}

TEST(DolphinMesh, SectionsAreSimplePolygons) {
  // The fins push each ring outwards within one half of it: no ring crosses itself.
  const lb::SectionedMesh& d = dolphin();
  const int M = lb::DolphinOptions{}.around;
  for (int i = 0; i < lb::DolphinOptions{}.stations; ++i) {
    const auto at = [&](int j) { return d.mesh.vertices[std::size_t(1 + i * M + (j % M))]; };
    int crossings = 0;
    for (int j = 0; j < M; ++j)
      for (int k = j + 2; k < M; ++k)
        if ((k + 1) % M != j && segments_cross(at(j), at(j + 1), at(k), at(k + 1))) ++crossings;
    EXPECT_EQ(crossings, 0) << "ring " << i + 1;
  }
}

TEST(DolphinMesh, SignedDistanceAgreesWithRayParity) {
  lb::TriangleMesh m = dolphin().mesh;
  lb::require_closed(m, "dolphin");
  const lb::MeshShape shape(m, "dolphin");
  const lb::Aabb box = shape.bounds();
  std::mt19937 rng(20240611);
  std::uniform_real_distribution<double> ux(box.lo.x(), box.hi.x()), uy(box.lo.y(), box.hi.y()),
      uz(box.lo.z(), box.hi.z());
  // 2000 points in the bounding box, and 2000 within 1 cm of a vertex (where a fold of the surface
  // would show: inside by the signed distance, outside by parity, or the reverse).
  std::uniform_int_distribution<std::size_t> vertex(0, m.vertices.size() - 1);
  std::uniform_real_distribution<double> offset(-0.01, 0.01);
  constexpr int points = 2000;
  // Too close to the surface for either test to be sure of its side (round-off): skipped.
  constexpr double undecided = 1e-9;
  int inside = 0, disagree = 0;
  for (int k = 0; k < 2 * points; ++k) {
    const Vec3 p =
        k < points ? Vec3(ux(rng), uy(rng), uz(rng))
                   : Vec3(m.vertices[vertex(rng)] + Vec3(offset(rng), offset(rng), offset(rng)));
    const double sd = shape.signed_distance(p);
    if (std::abs(sd) < undecided) continue;
    const bool by_parity = inside_by_x_ray_parity(m, p);
    inside += by_parity;
    if (by_parity != (sd < 0)) {
      ++disagree;
      ADD_FAILURE() << "at " << p.transpose() << ": signed distance " << sd << ", parity says "
                    << (by_parity ? "inside" : "outside");
    }
  }
  EXPECT_EQ(disagree, 0);
  EXPECT_GT(inside, points / 10);  // the test saw the inside, not only the empty box
}

TEST(DolphinMesh, StlRoundTripKeepsTheVolumeAndMeshDolphinMeetsItsTargets) {
  const auto dir = std::filesystem::temp_directory_path() / "leap_test_dolphin";
  std::filesystem::create_directories(dir);
  const auto file = dir / "dolphin.stl";
  std::ostringstream out, err;
  ASSERT_EQ(leap::drivers::mesh_dolphin(lb::DolphinOptions{}, file, out, err), 0) << err.str();
  EXPECT_EQ(out.str().find("OUT OF RANGE"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("watertight: yes  consistently oriented: yes"), std::string::npos)
      << out.str();
  lb::TriangleMesh back = lb::load_mesh(file);
  EXPECT_EQ(back.vertices.size(),
            dolphin().mesh.vertices.size());  // float32 keeps the vertices apart
  // 1e-6: the float32 coordinates of STL (relative rounding 6e-8) against the doubles.
  EXPECT_NEAR(lb::mesh_mass_properties(back).volume / measures().volume, 1.0, 1e-6);
  std::filesystem::remove_all(dir);
}

TEST(DolphinMesh, VolumeScalesWithTheCubeOfTheLength) {
  lb::DolphinOptions metre;
  metre.length = 1.0;
  const double v = lb::mesh_mass_properties(lb::make_dolphin(metre).mesh).volume;
  EXPECT_NEAR(v / measures().volume, std::pow(metre.length / lb::kDolphinPaperLength, 3), 1e-12);
}

TEST(DolphinMesh, RefusesOptionsItCannotBuild) {
  EXPECT_THROW(lb::make_dolphin({0.0, 200, 200}), std::invalid_argument);
  EXPECT_THROW(lb::make_dolphin({3.0, 8, 200}), std::invalid_argument);
  EXPECT_THROW(lb::make_dolphin({3.0, 200, 8}), std::invalid_argument);
}
