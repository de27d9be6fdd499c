#pragma once
// Closed triangle meshes (DESIGN 4): read (STL and OBJ by mesh_readers.hpp, PLY and whatever else
// assimp reads by assimp), welded by position, checked for watertightness and orientation, mass properties by the
// divergence theorem, and the signed distance to the surface from the closest triangle (a bounding
// volume hierarchy) with its sign from the angle-weighted pseudonormal of the closest feature
// (Baerentzen & Aanaes 2005, IEEE TVCG 11(3), 243: exact for a closed, consistently oriented
// manifold mesh).
#include <array>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "shapes.hpp"

namespace leap::body {

struct MeshError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct TriangleMesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> faces;  // counter-clockwise seen from outside once checked
};

// Topology of a welded mesh. Watertight: every edge shared by exactly two faces. Oriented: each of
// those edges traversed once in each direction.
struct MeshTopology {
  int vertices = 0, faces = 0, edges = 0;
  int boundary_edges = 0;      // used by one face
  int non_manifold_edges = 0;  // used by three or more faces
  int misoriented_edges = 0;   // used twice in the same direction (a flipped face)
  int degenerate_faces = 0;    // zero area (or repeated vertex)
  int components = 0;          // face sets connected through shared vertices
  bool watertight() const { return boundary_edges == 0 && non_manifold_edges == 0 && degenerate_faces == 0; }
  bool oriented() const { return misoriented_edges == 0; }
  int euler_characteristic() const { return vertices - edges + faces; }
};

// Reads a mesh file (STL and OBJ by mesh_readers.hpp, any other format by assimp, every mesh of
// its scene with its node transforms), times scale;
// vertices at the same position (to 1e-9 of the bounding-box diagonal) are merged. Throws MeshError
// naming the file when it cannot be read or holds no triangles.
TriangleMesh load_mesh(const std::filesystem::path& file, double scale = 1.0);

MeshTopology mesh_topology(const TriangleMesh& m);

// Volume, centroid and inertia about the centroid at unit density, by the divergence theorem: the
// sum over faces of the signed tetrahedra (origin, a, b, c), each with second moment
// V / 20 (a a^T + b b^T + c c^T + s s^T), s = a + b + c. The volume is negative when the faces are
// oriented inwards.
MassProperties mesh_mass_properties(const TriangleMesh& m);

// Refuses a mesh that is not watertight and consistently oriented (MeshError with the counts and
// what to do, naming `what`, e.g. the file); turns a consistently inward-facing mesh outwards and
// says so in `note` (empty otherwise).
void require_closed(TriangleMesh& m, const std::string& what, std::string* note = nullptr);

// A closed mesh as a Shape.
class MeshShape final : public Shape {
 public:
  // m must have passed require_closed.
  MeshShape(TriangleMesh m, std::string name);
  double signed_distance(const Vec3& p) const override;
  // The signed distance where the surface lies within `radius` of p, nullopt where it does not (the
  // tree's branches beyond the radius are not visited); with `gradient`, distance_gradient(p) there too
  // from the same closest point.
  std::optional<double> signed_distance_within(const Vec3& p, double radius, Vec3* gradient = nullptr) const;
  // The gradient of the signed distance at p (unit): from the closest point towards p, outwards;
  // the closest feature's pseudonormal where p lies on the surface.
  Vec3 distance_gradient(const Vec3& p) const;
  MassProperties mass_properties() const override { return mass_; }
  Aabb bounds() const override { return nodes_.empty() ? Aabb{} : nodes_[0].box; }
  double support(const Vec3& d) const override;  // over the vertices
  std::string describe() const override;
  const TriangleMesh& mesh() const { return mesh_; }
  // Moves the vertices (same count and faces; the surface must stay closed and not self-intersect):
  // normals and mass properties are recomputed and the bounding-volume tree is refitted, not rebuilt
  // (its topology stays that of the first vertices, so queries stay exact and only slow down if the
  // surface deforms far).
  void set_vertices(const std::vector<Vec3>& vertices);

 private:
  struct Node {
    Aabb box;
    int left = -1, right = -1;  // children, or -1 for a leaf
    int first = 0, count = 0;   // leaf: range in order_
  };
  int build(int first, int count, std::vector<Vec3>& centres);
  void surface_changed();
  void closest(int node, const Vec3& p, double& best2, int& face, Vec3& point, int& feature) const;

  TriangleMesh mesh_;
  std::string name_;
  MassProperties mass_;
  std::vector<Node> nodes_;
  std::vector<int> order_;
  std::vector<Vec3> face_normal_;                   // unit
  std::vector<std::array<Vec3, 3>> edge_normal_;    // per face, edge (v_k, v_k+1): sum of the two face normals
  std::vector<Vec3> vertex_normal_;                 // angle-weighted sum of face normals
  std::vector<std::array<Vec3, 3>> corner_weight_;  // per face, corner: its angle times the face normal
  std::vector<std::array<int, 4>> edge_slot_;       // per edge use: its two faces, the face using it, the edge's slot there
};

}  // namespace leap::body
