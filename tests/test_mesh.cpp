// Body geometry: analytic signed distances and mass properties against closed forms, meshes read
// through assimp (watertight accepted, broken refused), mesh mass properties against the
// polyhedron's exact values (box) and rigorous bounds (inscribed sphere), mesh signed distance
// against the analytic sphere and an independent ray-parity inside test.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <random>

#include "body/mesh.hpp"
#include "body/shapes.hpp"

namespace lb = leap::body;
using lb::Vec3;

namespace {

const std::filesystem::path kMeshes = std::filesystem::path(LEAP_TEST_DATA) / "meshes";

// Icosphere of radius r: the icosahedron subdivided `levels` times, vertices pushed to the sphere.
lb::TriangleMesh icosphere(double r, int levels) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  lb::TriangleMesh m;
  for (const auto& v : {Vec3(-1, t, 0), Vec3(1, t, 0), Vec3(-1, -t, 0), Vec3(1, -t, 0), Vec3(0, -1, t), Vec3(0, 1, t),
                        Vec3(0, -1, -t), Vec3(0, 1, -t), Vec3(t, 0, -1), Vec3(t, 0, 1), Vec3(-t, 0, -1), Vec3(-t, 0, 1)})
    m.vertices.push_back(v.normalized() * r);
  m.faces = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
             {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
             {3, 8, 9},  {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      const auto key = std::make_pair(std::min(a, b), std::max(a, b));
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      m.vertices.push_back((m.vertices[std::size_t(a)] + m.vertices[std::size_t(b)]).normalized() * r);
      return mid[key] = int(m.vertices.size()) - 1;
    };
    std::vector<std::array<int, 3>> next;
    for (const auto& f : m.faces) {
      const int a = midpoint(f[0], f[1]), b = midpoint(f[1], f[2]), c = midpoint(f[2], f[0]);
      next.push_back({f[0], a, c});
      next.push_back({f[1], b, a});
      next.push_back({f[2], c, b});
      next.push_back({a, b, c});
    }
    m.faces = next;
  }
  return m;
}

void write_obj(const lb::TriangleMesh& m, const std::filesystem::path& file) {
  std::ofstream o(file);
  o.precision(17);
  for (const Vec3& v : m.vertices) o << "v " << v.x() << " " << v.y() << " " << v.z() << "\n";
  for (const auto& f : m.faces) o << "f " << f[0] + 1 << " " << f[1] + 1 << " " << f[2] + 1 << "\n";
}

void write_ply(const lb::TriangleMesh& m, const std::filesystem::path& file) {
  std::ofstream o(file);
  o.precision(17);
  o << "ply\nformat ascii 1.0\nelement vertex " << m.vertices.size() << "\nproperty double x\nproperty double y\n"
    << "property double z\nelement face " << m.faces.size() << "\nproperty list uchar int vertex_indices\nend_header\n";
  for (const Vec3& v : m.vertices) o << v.x() << " " << v.y() << " " << v.z() << "\n";
  for (const auto& f : m.faces) o << "3 " << f[0] << " " << f[1] << " " << f[2] << "\n";
}

// Inside test independent of the pseudonormals: parity of the crossings of a ray along a fixed,
// irrational direction (Moeller-Trumbore intersection).
bool inside_by_parity(const lb::TriangleMesh& m, const Vec3& p) {
  const Vec3 d = Vec3(0.5773, 0.6421, 0.5043).normalized();
  int hits = 0;
  for (const auto& f : m.faces) {
    const Vec3 &a = m.vertices[std::size_t(f[0])], &b = m.vertices[std::size_t(f[1])], &c = m.vertices[std::size_t(f[2])];
    const Vec3 e1 = b - a, e2 = c - a, h = d.cross(e2);
    const double det = e1.dot(h);
    if (std::abs(det) < 1e-300) continue;
    const Vec3 s = p - a;
    const double u = s.dot(h) / det;
    if (u < 0 || u > 1) continue;
    const Vec3 q = s.cross(e1);
    const double v = d.dot(q) / det;
    if (v < 0 || u + v > 1) continue;
    if (e2.dot(q) / det > 0) ++hits;
  }
  return hits % 2 == 1;
}

double brute_force_ellipsoid_distance(const Vec3& a, const Vec3& p) {
  // Minimum over a fine parametric sampling of the surface, then local refinement.
  double best = 1e300, bt = 0, bp = 0;
  const int n = 400;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j < 2 * n; ++j) {
      const double th = M_PI * i / n, ph = M_PI * j / n;
      const Vec3 x(a.x() * std::sin(th) * std::cos(ph), a.y() * std::sin(th) * std::sin(ph), a.z() * std::cos(th));
      const double d = (x - p).norm();
      if (d < best) best = d, bt = th, bp = ph;
    }
  for (double h = M_PI / n; h > 1e-12; h *= 0.5)
    for (int k = 0; k < 40; ++k) {
      bool moved = false;
      for (const auto& [dt, dp] : {std::pair{h, 0.0}, {-h, 0.0}, {0.0, h}, {0.0, -h}}) {
        const double th = bt + dt, ph = bp + dp;
        const Vec3 x(a.x() * std::sin(th) * std::cos(ph), a.y() * std::sin(th) * std::sin(ph), a.z() * std::cos(th));
        const double d = (x - p).norm();
        if (d < best) best = d, bt = th, bp = ph, moved = true;
      }
      if (!moved) break;
    }
  return best;
}

}  // namespace

TEST(Shapes, AnalyticSignedDistances) {
  const lb::Sphere s(0.5);
  EXPECT_DOUBLE_EQ(s.signed_distance(Vec3(0.3, 0.4, 0.0)), 0.0);
  EXPECT_DOUBLE_EQ(s.signed_distance(Vec3(0, 0, 0)), -0.5);
  const lb::Box b(Vec3(1.0, 0.5, 0.25));
  EXPECT_NEAR(b.signed_distance(Vec3(0, 0, 0)), -0.25, 1e-15);           // nearest face z
  EXPECT_NEAR(b.signed_distance(Vec3(2, 0, 0)), 1.0, 1e-15);             // off a face
  EXPECT_NEAR(b.signed_distance(Vec3(2, 1.5, 0)), std::sqrt(2.0), 1e-15);  // off an edge
  EXPECT_NEAR(b.signed_distance(Vec3(2, 1.5, 1.25)), std::sqrt(3.0), 1e-15);  // off a corner
  const lb::Cylinder c(0.5, 1.0);
  EXPECT_NEAR(c.signed_distance(Vec3(0, 0, 0)), -0.5, 1e-15);
  EXPECT_NEAR(c.signed_distance(Vec3(0, 0, 0.8)), -0.2, 1e-15);
  EXPECT_NEAR(c.signed_distance(Vec3(0.6, 0.8, 0)), 0.5, 1e-15);
  EXPECT_NEAR(c.signed_distance(Vec3(1.1, 0, 1.4)), std::hypot(0.6, 0.4), 1e-15);  // off the rim
}

TEST(Shapes, EllipsoidDistanceMatchesBruteForce) {
  const Vec3 a(1.0, 0.6, 0.3);
  const lb::Ellipsoid e(a);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.4, 1.4);
  for (int k = 0; k < 40; ++k) {
    const Vec3 p(u(rng), 0.7 * u(rng), 0.5 * u(rng));
    const double d = e.signed_distance(p);
    const bool inside = p.cwiseQuotient(a).squaredNorm() < 1;
    EXPECT_EQ(d < 0, inside);
    EXPECT_NEAR(std::abs(d), brute_force_ellipsoid_distance(a, p), 1e-8) << p.transpose();
  }
  // Degenerate inside points (on the planes of the short axes) and the centre.
  EXPECT_NEAR(e.signed_distance(Vec3(0.2, 0, 0)), -brute_force_ellipsoid_distance(a, Vec3(0.2, 0, 0)), 1e-8);
  EXPECT_NEAR(e.signed_distance(Vec3(0.9, 0.1, 0)), -brute_force_ellipsoid_distance(a, Vec3(0.9, 0.1, 0)), 1e-8);
  EXPECT_NEAR(e.signed_distance(Vec3(0, 0, 0)), -0.3, 1e-15);
}

TEST(Shapes, MassPropertiesClosedForms) {
  // Sphere 2/5 m r^2; box m (b^2 + c^2) / 12 with full edges; cylinder m r^2 / 2 and m (3 r^2 + L^2) / 12.
  const auto s = lb::Sphere(0.5).mass_properties();
  EXPECT_NEAR(s.volume, M_PI / 6, 1e-15);
  EXPECT_NEAR(s.inertia(0, 0), 0.4 * s.volume * 0.25, 1e-15);
  const auto b = lb::Box(Vec3(1, 0.5, 0.25)).mass_properties();
  EXPECT_NEAR(b.volume, 1.0, 1e-15);
  EXPECT_NEAR(b.inertia(0, 0), (1.0 + 0.25) / 12, 1e-15);
  EXPECT_NEAR(b.inertia(2, 2), (4.0 + 1.0) / 12, 1e-15);
  const auto c = lb::Cylinder(0.5, 1.0).mass_properties();
  EXPECT_NEAR(c.volume, M_PI * 0.25 * 2, 1e-15);
  EXPECT_NEAR(c.inertia(2, 2), c.volume * 0.25 / 2, 1e-15);
  EXPECT_NEAR(c.inertia(0, 0), c.volume * (3 * 0.25 + 4) / 12, 1e-14);
  const auto e = lb::Ellipsoid(Vec3(1, 0.6, 0.3)).mass_properties();
  EXPECT_NEAR(e.volume, 4.0 / 3.0 * M_PI * 0.18, 1e-15);
  EXPECT_NEAR(e.inertia(0, 0), e.volume * (0.36 + 0.09) / 5, 1e-15);
}

TEST(Shapes, SolidFractionIsTheCoveredPartOfACellCutByAPlane) {
  EXPECT_DOUBLE_EQ(lb::solid_fraction(0.0, 1.0), 0.5);
  EXPECT_DOUBLE_EQ(lb::solid_fraction(-0.25, 0.5), 1.0);
  EXPECT_DOUBLE_EQ(lb::solid_fraction(0.1, 1.0), 0.4);
  EXPECT_DOUBLE_EQ(lb::solid_fraction(0.7, 1.0), 0.0);
}

TEST(Mesh, BoxStlMassPropertiesAreExact) {
  lb::TriangleMesh m = lb::load_mesh(kMeshes / "box_2x1x0.5.stl");
  const lb::MeshTopology t = lb::mesh_topology(m);
  EXPECT_EQ(t.vertices, 8);  // the STL's 36 corners welded
  EXPECT_EQ(t.faces, 12);
  EXPECT_TRUE(t.watertight());
  EXPECT_TRUE(t.oriented());
  EXPECT_EQ(t.euler_characteristic(), 2);
  const lb::MassProperties mp = lb::mesh_mass_properties(m);
  // Box [1, 3] x [-0.5, 0.5] x [0, 0.5]: V = 1, centroid (2, 0, 0.25), I = V (b^2 + c^2) / 12.
  EXPECT_NEAR(mp.volume, 1.0, 1e-14);
  EXPECT_NEAR((mp.centroid - Vec3(2, 0, 0.25)).norm(), 0.0, 1e-14);
  EXPECT_NEAR(mp.inertia(0, 0), (1.0 + 0.25) / 12, 1e-14);
  EXPECT_NEAR(mp.inertia(1, 1), (4.0 + 0.25) / 12, 1e-14);
  EXPECT_NEAR(mp.inertia(2, 2), (4.0 + 1.0) / 12, 1e-14);
  EXPECT_NEAR(mp.inertia(0, 1), 0.0, 1e-14);
  // Scale 2: volume x 8, inertia x 32.
  const lb::MassProperties m2 = lb::mesh_mass_properties(lb::load_mesh(kMeshes / "box_2x1x0.5.stl", 2.0));
  EXPECT_NEAR(m2.volume, 8.0, 1e-13);
  EXPECT_NEAR(m2.inertia(2, 2), 32 * 5.0 / 12, 1e-12);
  // Signed distance of the mesh equals the analytic box's.
  const lb::MeshShape shape(m, "box");
  const lb::Box box(Vec3(1, 0.5, 0.25));
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  for (int k = 0; k < 200; ++k) {
    const Vec3 p(u(rng), u(rng), u(rng));
    EXPECT_NEAR(shape.signed_distance(p + Vec3(2, 0, 0.25)), box.signed_distance(p), 1e-13) << p.transpose();
  }
}

TEST(Mesh, SphereMeshMassPropertiesWithinTheInscribedAndCircumscribedSpheres) {
  const double r = 0.3;
  const lb::TriangleMesh ico = icosphere(r, 4);  // 5120 faces
  const auto dir = std::filesystem::temp_directory_path() / "leap_test_mesh";
  std::filesystem::create_directories(dir);
  write_obj(ico, dir / "sphere.obj");
  write_ply(ico, dir / "sphere.ply");
  for (const char* name : {"sphere.obj", "sphere.ply"}) {
    lb::TriangleMesh m = lb::load_mesh(dir / name);
    const lb::MeshTopology t = lb::mesh_topology(m);
    EXPECT_EQ(t.faces, 5120) << name;
    EXPECT_EQ(t.vertices, 2562) << name;
    EXPECT_TRUE(t.watertight() && t.oriented()) << name;
    EXPECT_EQ(t.components, 1);
    // The polyhedron lies between the sphere through its vertices (r) and the one tangent to its
    // nearest face (r_in): V and the polar moment int |x|^2 dV = (3/2) tr(I) are bounded by theirs.
    double r_in = r;
    for (const auto& f : m.faces) {
      const Vec3 &a = m.vertices[std::size_t(f[0])], &b = m.vertices[std::size_t(f[1])], &c = m.vertices[std::size_t(f[2])];
      r_in = std::min(r_in, std::abs(a.dot((b - a).cross(c - a).normalized())));
    }
    const lb::MassProperties mp = lb::mesh_mass_properties(m);
    const auto V = [](double R) { return 4.0 / 3.0 * M_PI * R * R * R; };
    const auto polar = [](double R) { return 4.0 / 5.0 * M_PI * std::pow(R, 5); };
    EXPECT_GT(mp.volume, V(r_in));
    EXPECT_LT(mp.volume, V(r));
    EXPECT_GT(0.5 * mp.inertia.trace(), polar(r_in));
    EXPECT_LT(0.5 * mp.inertia.trace(), polar(r));
    EXPECT_LT(mp.centroid.norm(), 1e-14);
    EXPECT_LT(std::abs(mp.inertia(0, 1)) + std::abs(mp.inertia(0, 2)) + std::abs(mp.inertia(1, 2)), 1e-12 * mp.inertia(0, 0));
    // Distance: between that to the sphere of radius r and that to the sphere r_in.
    const lb::MeshShape shape(m, name);
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-0.5, 0.5);
    for (int k = 0; k < 300; ++k) {
      const Vec3 p(u(rng), u(rng), u(rng));
      const double d = shape.signed_distance(p), lo = p.norm() - r, hi = p.norm() - r_in;
      EXPECT_GE(d, lo - 1e-12) << p.transpose();
      EXPECT_LE(d, hi + 1e-12) << p.transpose();
    }
  }
  std::filesystem::remove_all(dir);
}

TEST(Mesh, FishIsWatertightAndItsSignAgreesWithRayParity) {
  lb::TriangleMesh m = lb::load_mesh(kMeshes / "blub_fish_low_resolution.obj");
  const lb::MeshTopology t = lb::mesh_topology(m);
  EXPECT_EQ(t.vertices, 945);  // the file's counts (tests/data/meshes/README.md)
  EXPECT_EQ(t.faces, 1886);
  EXPECT_EQ(t.boundary_edges, 0);
  EXPECT_EQ(t.non_manifold_edges, 0);
  EXPECT_EQ(t.components, 1);
  EXPECT_EQ(t.euler_characteristic(), 2);  // genus 0
  std::string note;
  EXPECT_NO_THROW(lb::require_closed(m, "fish", &note));
  const lb::MeshShape shape(m, "fish");
  EXPECT_GT(shape.mass_properties().volume, 0);
  const lb::Aabb box = shape.bounds();
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  int inside = 0;
  for (int k = 0; k < 2000; ++k) {
    const Vec3 p = box.lo + (box.hi - box.lo).cwiseProduct(Vec3(u(rng), u(rng), u(rng)));
    const bool in = shape.signed_distance(p) < 0;
    EXPECT_EQ(in, inside_by_parity(m, p)) << p.transpose();
    inside += in;
  }
  EXPECT_GT(inside, 100);  // the sample did probe the inside
}

TEST(Mesh, InwardMeshIsTurnedOutwards) {
  lb::TriangleMesh m = icosphere(1.0, 1);
  for (auto& f : m.faces) std::swap(f[1], f[2]);
  EXPECT_LT(lb::mesh_mass_properties(m).volume, 0);
  std::string note;
  lb::require_closed(m, "inverted sphere", &note);
  EXPECT_NE(note.find("inwards"), std::string::npos);
  EXPECT_GT(lb::mesh_mass_properties(m).volume, 0);
}

TEST(Mesh, BrokenMeshesAreRefusedWithTheirCounts) {
  lb::TriangleMesh dolphin = lb::load_mesh(kMeshes / "atlantis_dolphin_rest.obj");
  const lb::MeshTopology t = lb::mesh_topology(dolphin);
  // Counts stated in tests/data/meshes/README.md (from the team's geometry notes).
  EXPECT_EQ(t.vertices, 111);
  EXPECT_EQ(t.boundary_edges, 29);
  EXPECT_EQ(t.non_manifold_edges, 2);
  EXPECT_EQ(t.components, 4);
  try {
    lb::require_closed(dolphin, "atlantis_dolphin_rest.obj");
    FAIL() << "a mesh with holes was accepted";
  } catch (const lb::MeshError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("atlantis_dolphin_rest.obj"), std::string::npos) << w;
    EXPECT_NE(w.find("29 boundary edges"), std::string::npos) << w;
    EXPECT_NE(w.find("2 non-manifold edges"), std::string::npos) << w;
  }
  // One flipped face: consistently oriented no more.
  lb::TriangleMesh flipped = icosphere(1.0, 1);
  std::swap(flipped.faces[3][1], flipped.faces[3][2]);
  EXPECT_EQ(lb::mesh_topology(flipped).misoriented_edges, 3);
  EXPECT_THROW(lb::require_closed(flipped, "flipped"), lb::MeshError);
  // Missing and unreadable files.
  EXPECT_THROW(lb::load_mesh(kMeshes / "no_such_mesh.stl"), lb::MeshError);
  EXPECT_THROW(lb::load_mesh(kMeshes / "README.md"), lb::MeshError);
}

// LEAP's STL and OBJ readers (body/mesh_readers.hpp): binary and ASCII STL give the same solid,
// OBJ polygons and relative indices are read, and every bad count, index or number is refused
// with the line it is on.
TEST(Mesh, StlAndObjReadersAgreeAndNameTheLineOfAnError) {
  const auto dir = std::filesystem::temp_directory_path() / "leap_test_mesh_readers";
  std::filesystem::create_directories(dir);
  const lb::TriangleMesh ico = icosphere(0.3, 2);  // 320 faces
  {
    std::ofstream a(dir / "ascii.stl");
    a << "solid ico\n";
    for (const auto& f : ico.faces) {
      a << " facet normal 0 0 0\n  outer loop\n";
      for (int k : f) a << "   vertex " << std::setprecision(17) << ico.vertices[std::size_t(k)].transpose() << "\n";
      a << "  endloop\n endfacet\n";
    }
    a << "endsolid ico\n";
    std::ofstream b(dir / "binary.stl", std::ios::binary);
    b << std::string(80, ' ');
    const std::uint32_t n = std::uint32_t(ico.faces.size());
    b.write(reinterpret_cast<const char*>(&n), 4);
    for (const auto& f : ico.faces) {
      float rec[12] = {0, 0, 0};
      for (int k = 0; k < 3; ++k)
        for (int a2 = 0; a2 < 3; ++a2) rec[3 + 3 * k + a2] = float(ico.vertices[std::size_t(f[std::size_t(k)])][a2]);
      b.write(reinterpret_cast<const char*>(rec), 48);
      b.write("\0\0", 2);
    }
  }
  const lb::TriangleMesh a = lb::load_mesh(dir / "ascii.stl"), b = lb::load_mesh(dir / "binary.stl");
  EXPECT_EQ(lb::mesh_topology(a).vertices, int(ico.vertices.size()));  // the corners welded
  EXPECT_EQ(lb::mesh_topology(b).vertices, int(ico.vertices.size()));
  const double v0 = lb::mesh_mass_properties(ico).volume;
  EXPECT_NEAR(lb::mesh_mass_properties(a).volume, v0, 1e-15);
  EXPECT_NEAR(lb::mesh_mass_properties(b).volume, v0, 1e-7 * v0);  // float32 coordinates

  // A unit cube of six quads, with v/t/n and negative (relative) vertex numbers: 12 triangles, V = 1.
  auto write = [&](const char* name, const std::string& text) {
    std::ofstream(dir / name) << text;
    return dir / name;
  };
  const std::string cube_v = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\nvt 0 0\nvn 0 0 1\n";
  lb::TriangleMesh cube = lb::load_mesh(write("cube.obj", cube_v +
      "f 1/1/1 4/1/1 3/1/1 2/1/1\nf 5//1 6//1 7//1 8//1\nf 1 2 6 5\nf 2 3 7 6\nf -5 -1 -2 -6 # 3 4 8 7\nf 4 1 5 8\n"));
  EXPECT_EQ(lb::mesh_topology(cube).faces, 12);
  lb::require_closed(cube, "cube.obj");
  EXPECT_NEAR(lb::mesh_mass_properties(cube).volume, 1.0, 1e-15);

  auto refused = [&](const std::filesystem::path& f, const char* says) {
    try {
      lb::TriangleMesh m = lb::load_mesh(f);
      lb::require_closed(m, f.string());
    } catch (const lb::MeshError& e) {
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
      return;
    }
    ADD_FAILURE() << f << " was accepted";
  };
  refused(write("index.obj", cube_v + "f 1 2 3\nf 1 2 9\n"), "line 12: vertex 9 of 8");
  refused(write("relative.obj", "v 0 0 0\nf -1 -2 -3\n"), "line 2: vertex -2 before the first vertex");
  refused(write("number.obj", "v 0 0 0\nv 1 x 0\n"), "line 2: not a number: x");
  refused(write("nan.obj", "v 0 0 0\nv 1 nan 0\nv 0 1 0\nf 1 2 3\n"), "not a finite number");
  refused(write("two.stl", "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nendloop\nendfacet\nendsolid s\n"),
          "line 2: a facet needs three vertices, it has 2");
  refused(write("short.stl", std::string(84, 'x')), "neither binary STL");
  // A closed, oriented surface that encloses nothing: one triangle, twice, with opposite normals.
  refused(write("pillow.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 3 2\n"), "encloses no volume");
}

// The support function max_x d . x (body.csv's low_m and high_m): exact for the analytic shapes and
// a mesh's vertices; the default from the bounds is an upper bound.
TEST(Shapes, SupportFunctions) {
  const Vec3 d = Vec3(1.0, -2.0, 0.5);
  EXPECT_NEAR(lb::Sphere(0.3).support(d), 0.3 * std::sqrt(5.25), 1e-15);
  EXPECT_NEAR(lb::Box(Vec3(1.0, 0.5, 0.25)).support(d), 1.0 + 1.0 + 0.125, 1e-15);
  EXPECT_NEAR(lb::Ellipsoid(Vec3(1.0, 0.5, 0.25)).support(d), std::sqrt(2.015625), 1e-15);
  EXPECT_NEAR(lb::Cylinder(0.5, 2.0).support(d), 0.5 * std::sqrt(5.0) + 2.0 * 0.5, 1e-15);
  const lb::MeshShape box(lb::load_mesh(kMeshes / "box_2x1x0.5.stl"), "box");
  EXPECT_NEAR(box.support(Vec3(0, 1, 0)), 0.5, 1e-12);  // the box [1, 3] x [-0.5, 0.5] x [0, 0.5]
  EXPECT_NEAR(box.support(Vec3(-1, 0, 0)), -1.0, 1e-12);
  EXPECT_NEAR(box.support(Vec3(1, 1, 1)), 3.0 + 0.5 + 0.5, 1e-12);
}
