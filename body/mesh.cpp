#include "mesh.hpp"

#include <algorithm>
#include <limits>
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <cctype>
#include <cmath>
#include <map>
#include <numeric>
#include <sstream>
#include <unordered_map>

#include "mesh_readers.hpp"

namespace leap::body {

namespace {

// Undirected edge key and the directions it was used in.
struct EdgeUse {
  int forward = 0, backward = 0;  // a -> b with a < b, and b -> a
  int face[2] = {-1, -1};         // the first two faces using it
  int total() const { return forward + backward; }
};

std::map<std::pair<int, int>, EdgeUse> edge_map(const TriangleMesh& m) {
  std::map<std::pair<int, int>, EdgeUse> edges;
  for (int f = 0; f < int(m.faces.size()); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = m.faces[std::size_t(f)][std::size_t(k)], b = m.faces[std::size_t(f)][std::size_t((k + 1) % 3)];
      if (a == b) continue;
      EdgeUse& e = edges[{std::min(a, b), std::max(a, b)}];
      (a < b ? e.forward : e.backward) += 1;
      const int used = e.total() - 1;
      if (used < 2) e.face[used] = f;
    }
  return edges;
}

int find_root(std::vector<int>& parent, int i) {
  while (parent[std::size_t(i)] != i) i = parent[std::size_t(i)] = parent[std::size_t(parent[std::size_t(i)])];
  return i;
}

Vec3 face_normal(const TriangleMesh& m, int f) {
  const auto& t = m.faces[std::size_t(f)];
  const Vec3 &a = m.vertices[std::size_t(t[0])], &b = m.vertices[std::size_t(t[1])], &c = m.vertices[std::size_t(t[2])];
  return (b - a).cross(c - a);
}

}  // namespace

namespace {

// Any format that assimp reads, every mesh of the scene with its node transforms.
RawMesh read_with_assimp(const std::filesystem::path& file) {
  Assimp::Importer importer;
  // No aiProcess_JoinIdenticalVertices: it also compares normals and texture coordinates, so an OBJ
  // with per-face normals would stay split; LEAP welds by position below. ValidateDataStructure
  // first: an index out of range in the file made the later steps abort.
  const aiScene* scene = nullptr;
  try {
    scene = importer.ReadFile(file.string(), aiProcess_ValidateDataStructure | aiProcess_Triangulate | aiProcess_PreTransformVertices);
  } catch (const std::bad_alloc&) {  // a corrupt count in the header
    throw MeshError(file.string() + ": assimp ran out of memory reading it (a corrupt element count?)");
  } catch (const std::length_error&) {
    throw MeshError(file.string() + ": assimp ran out of memory reading it (a corrupt element count?)");
  }
  if (!scene || !scene->mRootNode) throw MeshError(file.string() + ": assimp cannot read it: " + importer.GetErrorString());
  RawMesh raw;
  for (unsigned k = 0; k < scene->mNumMeshes; ++k) {
    const aiMesh* mesh = scene->mMeshes[k];
    const int base = int(raw.vertices.size());
    for (unsigned v = 0; v < mesh->mNumVertices; ++v)
      raw.vertices.emplace_back(double(mesh->mVertices[v].x), double(mesh->mVertices[v].y), double(mesh->mVertices[v].z));
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines
      raw.faces.push_back({base + int(face.mIndices[0]), base + int(face.mIndices[1]), base + int(face.mIndices[2])});
    }
  }
  return raw;
}

}  // namespace

TriangleMesh load_mesh(const std::filesystem::path& file, double scale) {
  if (!std::filesystem::exists(file)) throw MeshError(file.string() + ": no such file");
  if (!std::filesystem::is_regular_file(file)) throw MeshError(file.string() + ": not a regular file");
  if (!(scale > 0) || !std::isfinite(scale)) throw MeshError(file.string() + ": the scale must be positive");
  std::string ext = file.extension().string();
  for (char& ch : ext) ch = char(std::tolower(static_cast<unsigned char>(ch)));
  RawMesh read = ext == ".stl"   ? read_stl(read_file_bytes(file), file.string())
                 : ext == ".obj" ? read_obj(read_file_bytes(file), file.string())
                                 : read_with_assimp(file);
  std::vector<Vec3>& raw = read.vertices;
  const std::vector<std::array<int, 3>>& raw_faces = read.faces;
  for (Vec3& v : raw) v *= scale;
  if (raw_faces.empty()) throw MeshError(file.string() + ": no triangles in the file");
  Aabb box;
  for (const Vec3& v : raw) {
    // 1e100 m: beyond it the welding key, the face areas and the volume overflow.
    if (!v.allFinite() || v.cwiseAbs().maxCoeff() > 1e100)
      throw MeshError(file.string() + ": a vertex coordinate is not a finite number of sensible size (|x| <= 1e100)");
    box.add(v);
  }
  const double tol = 1e-9 * std::max((box.hi - box.lo).norm(), 1e-300);
  std::map<std::array<long long, 3>, int> index;
  std::vector<int> map(raw.size());
  TriangleMesh m;
  for (std::size_t v = 0; v < raw.size(); ++v) {
    const std::array<long long, 3> key{std::llround((raw[v].x() - box.lo.x()) / tol), std::llround((raw[v].y() - box.lo.y()) / tol),
                                       std::llround((raw[v].z() - box.lo.z()) / tol)};
    auto [it, added] = index.emplace(key, int(m.vertices.size()));
    if (added) m.vertices.push_back(raw[v]);
    map[v] = it->second;
  }
  for (const auto& f : raw_faces) m.faces.push_back({map[std::size_t(f[0])], map[std::size_t(f[1])], map[std::size_t(f[2])]});
  return m;
}

MeshTopology mesh_topology(const TriangleMesh& m) {
  MeshTopology t;
  t.vertices = int(m.vertices.size());
  t.faces = int(m.faces.size());
  Aabb box;
  for (const Vec3& v : m.vertices) box.add(v);
  const double diag = (box.hi - box.lo).norm();
  for (int f = 0; f < t.faces; ++f) {
    const auto& q = m.faces[std::size_t(f)];
    if (q[0] == q[1] || q[1] == q[2] || q[2] == q[0] || face_normal(m, f).norm() <= 1e-24 * diag * diag) ++t.degenerate_faces;
  }
  const auto edges = edge_map(m);
  t.edges = int(edges.size());
  for (const auto& [key, e] : edges) {
    if (e.total() == 1) ++t.boundary_edges;
    if (e.total() > 2) ++t.non_manifold_edges;
    if (e.total() == 2 && (e.forward == 2 || e.backward == 2)) ++t.misoriented_edges;
  }
  // Components: sets of faces connected through shared vertices.
  std::vector<int> parent(m.vertices.size());
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<char> used(m.vertices.size(), 0);
  for (const auto& f : m.faces)
    for (int k = 0; k < 3; ++k) {
      used[std::size_t(f[std::size_t(k)])] = 1;
      parent[std::size_t(find_root(parent, f[std::size_t(k)]))] = find_root(parent, f[std::size_t((k + 1) % 3)]);
    }
  for (int v = 0; v < t.vertices; ++v)
    if (used[std::size_t(v)] && find_root(parent, v) == v) ++t.components;
  return t;
}

MassProperties mesh_mass_properties(const TriangleMesh& m) {
  // Relative to a vertex of the mesh (not the file's origin) to keep the round-off small.
  const Vec3 o = m.vertices.empty() ? Vec3::Zero() : m.vertices[0];
  // Sums over fixed blocks of faces, in parallel, then over the blocks in order: the result does not
  // depend on the thread count.
  constexpr std::size_t kBlock = 2048;
  const long blocks = long((m.faces.size() + kBlock - 1) / kBlock);
  struct Part {
    double V = 0;
    Vec3 first = Vec3::Zero();
    Mat3 second = Mat3::Zero();
  };
  std::vector<Part> parts(static_cast<std::size_t>(blocks));
#pragma omp parallel for schedule(static) if (blocks > 1)
  for (long k = 0; k < blocks; ++k) {
    Part& p = parts[std::size_t(k)];
    const std::size_t end = std::min(m.faces.size(), std::size_t(k + 1) * kBlock);
    for (std::size_t i = std::size_t(k) * kBlock; i < end; ++i) {
      const auto& f = m.faces[i];
      const Vec3 a = m.vertices[std::size_t(f[0])] - o, b = m.vertices[std::size_t(f[1])] - o, c = m.vertices[std::size_t(f[2])] - o;
      const double v = a.dot(b.cross(c)) / 6.0;
      const Vec3 s = a + b + c;
      p.V += v;
      p.first += v * s / 4.0;
      p.second += v / 20.0 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
    }
  }
  double V = 0;
  Vec3 first = Vec3::Zero();
  Mat3 second = Mat3::Zero();
  for (const Part& p : parts) {
    V += p.V;
    first += p.first;
    second += p.second;
  }
  MassProperties mp;
  mp.volume = V;
  if (V == 0) return mp;
  const Vec3 g = first / V;  // centroid relative to o
  const Mat3 C = second - V * g * g.transpose();  // second moment about the centroid
  mp.centroid = g + o;
  mp.inertia = Mat3::Identity() * C.trace() - C;
  return mp;
}

void require_closed(TriangleMesh& m, const std::string& what, std::string* note) {
  const MeshTopology t = mesh_topology(m);
  if (!t.watertight()) {
    std::ostringstream s;
    s << what << ": the mesh is not watertight (" << t.boundary_edges << " boundary edges, " << t.non_manifold_edges
      << " non-manifold edges, " << t.degenerate_faces << " degenerate faces, " << t.components
      << " components); a body needs a closed surface: close the holes, give sheets (fins) a thickness, remove "
         "zero-area triangles";
    throw MeshError(s.str());
  }
  if (!t.oriented()) {
    std::ostringstream s;
    s << what << ": the faces are not consistently oriented (" << t.misoriented_edges
      << " edges traversed twice in the same direction); reorient the mesh (all normals outwards)";
    throw MeshError(s.str());
  }
  const double V = mesh_mass_properties(m).volume;
  Aabb box;
  for (const Vec3& v : m.vertices) box.add(v);
  const double diag = (box.hi - box.lo).norm();
  // A closed surface can still enclose nothing: two copies of a sheet with opposite normals.
  if (!(std::abs(V) > 1e-9 * diag * diag * diag)) {
    std::ostringstream s;
    s << what << ": the closed surface encloses no volume (" << V << " m^3 against a bounding-box diagonal of " << diag
      << " m): a body needs a solid, not a doubled sheet";
    throw MeshError(s.str());
  }
  if (V < 0) {
    for (auto& f : m.faces) std::swap(f[1], f[2]);
    if (note) *note = what + ": the face normals pointed inwards; the faces were reversed";
  } else if (note) {
    note->clear();
  }
}

MeshShape::MeshShape(TriangleMesh m, std::string name) : mesh_(std::move(m)), name_(std::move(name)) {
  const std::size_t F = mesh_.faces.size();
  // Each edge's two (face, edge slot) uses, for the edge pseudonormals.
  for (const auto& [key, e] : edge_map(mesh_))
    for (int side = 0; side < 2; ++side) {
      const auto& q = mesh_.faces[std::size_t(e.face[side])];
      for (int k = 0; k < 3; ++k) {
        const int a = q[std::size_t(k)], b = q[std::size_t((k + 1) % 3)];
        if (std::min(a, b) == key.first && std::max(a, b) == key.second) edge_slot_.push_back({e.face[0], e.face[1], e.face[side], k});
      }
    }
  surface_changed();
  order_.resize(F);
  std::iota(order_.begin(), order_.end(), 0);
  std::vector<Vec3> centres(F);
  for (std::size_t f = 0; f < F; ++f) {
    const auto& q = mesh_.faces[f];
    centres[f] = (mesh_.vertices[std::size_t(q[0])] + mesh_.vertices[std::size_t(q[1])] + mesh_.vertices[std::size_t(q[2])]) / 3.0;
  }
  nodes_.reserve(2 * F);
  if (F > 0) build(0, int(F), centres);
}

// Mass properties and the face, edge and vertex pseudonormals of the current vertices.
void MeshShape::surface_changed() {
  mass_ = mesh_mass_properties(mesh_);
  const long F = long(mesh_.faces.size());
  face_normal_.resize(std::size_t(F));
  edge_normal_.resize(std::size_t(F));
  corner_weight_.resize(std::size_t(F));
#pragma omp parallel for schedule(static)
  for (long f = 0; f < F; ++f) {
    const Vec3 n = face_normal(mesh_, int(f)).normalized();
    face_normal_[std::size_t(f)] = n;
    const auto& q = mesh_.faces[std::size_t(f)];
    for (int k = 0; k < 3; ++k) {
      const Vec3& v = mesh_.vertices[std::size_t(q[std::size_t(k)])];
      const Vec3 e1 = (mesh_.vertices[std::size_t(q[std::size_t((k + 1) % 3)])] - v).normalized();
      const Vec3 e2 = (mesh_.vertices[std::size_t(q[std::size_t((k + 2) % 3)])] - v).normalized();
      corner_weight_[std::size_t(f)][std::size_t(k)] = std::acos(std::clamp(e1.dot(e2), -1.0, 1.0)) * n;
    }
  }
  // Vertex pseudonormals: the corners' angle-weighted normals added in face order, on one thread.
  vertex_normal_.assign(mesh_.vertices.size(), Vec3::Zero());
  for (long f = 0; f < F; ++f)
    for (int k = 0; k < 3; ++k)
      vertex_normal_[std::size_t(mesh_.faces[std::size_t(f)][std::size_t(k)])] += corner_weight_[std::size_t(f)][std::size_t(k)];
  const long E = long(edge_slot_.size());
#pragma omp parallel for schedule(static)
  for (long e = 0; e < E; ++e) {
    const auto& [f0, f1, f, k] = edge_slot_[std::size_t(e)];
    edge_normal_[std::size_t(f)][std::size_t(k)] = face_normal_[std::size_t(f0)] + face_normal_[std::size_t(f1)];
  }
}

void MeshShape::set_vertices(const std::vector<Vec3>& vertices) {
  if (vertices.size() != mesh_.vertices.size())
    throw MeshError(name_ + ": set_vertices needs " + std::to_string(mesh_.vertices.size()) + " vertices, got " +
                    std::to_string(vertices.size()));
  mesh_.vertices = vertices;
  surface_changed();
  // Refit: the leaves from their faces (in parallel), then every other node from its children's
  // (nodes are stored parents first).
  const long nodes = long(nodes_.size());
#pragma omp parallel for schedule(static)
  for (long i = 0; i < nodes; ++i) {
    Node& n = nodes_[std::size_t(i)];
    if (n.left >= 0) continue;
    Aabb box;
    for (int k = n.first; k < n.first + n.count; ++k)
      for (int j = 0; j < 3; ++j) box.add(mesh_.vertices[std::size_t(mesh_.faces[std::size_t(order_[std::size_t(k)])][std::size_t(j)])]);
    n.box = box;
  }
  for (std::size_t i = nodes_.size(); i-- > 0;) {
    Node& n = nodes_[i];
    if (n.left < 0) continue;
    Aabb box;
    box.add(nodes_[std::size_t(n.left)].box);
    box.add(nodes_[std::size_t(n.right)].box);
    n.box = box;
  }
}

int MeshShape::build(int first, int count, std::vector<Vec3>& centres) {
  const int id = int(nodes_.size());
  nodes_.emplace_back();
  Aabb box, cbox;
  for (int k = first; k < first + count; ++k) {
    const auto& q = mesh_.faces[std::size_t(order_[std::size_t(k)])];
    for (int j = 0; j < 3; ++j) box.add(mesh_.vertices[std::size_t(q[std::size_t(j)])]);
    cbox.add(centres[std::size_t(order_[std::size_t(k)])]);
  }
  nodes_[std::size_t(id)].box = box;
  if (count <= 4) {
    nodes_[std::size_t(id)].first = first;
    nodes_[std::size_t(id)].count = count;
    return id;
  }
  int axis = 0;
  (cbox.hi - cbox.lo).maxCoeff(&axis);
  const int half = count / 2;
  std::nth_element(order_.begin() + first, order_.begin() + first + half, order_.begin() + first + count,
                   [&](int a, int b) { return centres[std::size_t(a)][axis] < centres[std::size_t(b)][axis]; });
  const int l = build(first, half, centres);
  const int r = build(first + half, count - half, centres);
  nodes_[std::size_t(id)].left = l;
  nodes_[std::size_t(id)].right = r;
  return id;
}

namespace {

// Closest point on triangle abc to p, with the feature it lies on: 0 the face, 1..3 the vertices
// a, b, c, 4..6 the edges ab, bc, ca (barycentric region test, Ericson, Real-Time Collision
// Detection, 2005, sec. 5.1.5).
Vec3 closest_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c, int& feature) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return feature = 1, a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return feature = 2, b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return feature = 4, a + ab * (d1 / (d1 - d3));
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return feature = 3, c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return feature = 6, a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return feature = 5, b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const double den = 1.0 / (va + vb + vc);
  feature = 0;
  return a + ab * (vb * den) + ac * (vc * den);
}

}  // namespace

void MeshShape::closest(int node, const Vec3& p, double& best2, int& face, Vec3& point, int& feature) const {
  const Node& n = nodes_[std::size_t(node)];
  if (n.left < 0) {
    for (int k = n.first; k < n.first + n.count; ++k) {
      const int f = order_[std::size_t(k)];
      const auto& q = mesh_.faces[std::size_t(f)];
      int feat;
      const Vec3 c = closest_on_triangle(p, mesh_.vertices[std::size_t(q[0])], mesh_.vertices[std::size_t(q[1])],
                                         mesh_.vertices[std::size_t(q[2])], feat);
      const double d2 = (p - c).squaredNorm();
      if (d2 < best2) {
        best2 = d2;
        face = f;
        point = c;
        feature = feat;
      }
    }
    return;
  }
  const double dl = nodes_[std::size_t(n.left)].box.distance(p), dr = nodes_[std::size_t(n.right)].box.distance(p);
  const int first = dl <= dr ? n.left : n.right, second = dl <= dr ? n.right : n.left;
  const double d1 = std::min(dl, dr), d2 = std::max(dl, dr);
  if (d1 * d1 < best2) closest(first, p, best2, face, point, feature);
  if (d2 * d2 < best2) closest(second, p, best2, face, point, feature);
}

double MeshShape::signed_distance(const Vec3& p) const { return *signed_distance_within(p, 1e150); }

std::optional<double> MeshShape::signed_distance_within(const Vec3& p, double radius, Vec3* gradient) const {
  double best2 = radius * radius;
  int face = -1, feature = 0;
  Vec3 point = Vec3::Zero();
  closest(0, p, best2, face, point, feature);
  if (face < 0) return std::nullopt;
  const auto& q = mesh_.faces[std::size_t(face)];
  Vec3 normal;
  if (feature == 0) normal = face_normal_[std::size_t(face)];
  else if (feature <= 3) normal = vertex_normal_[std::size_t(q[std::size_t(feature - 1)])];
  else normal = edge_normal_[std::size_t(face)][std::size_t(feature - 4)];
  const Vec3 d = p - point;
  const bool inside = d.dot(normal) < 0;
  if (gradient) {
    const double n = d.norm();
    if (n <= 1e-12 * (nodes_[0].box.hi - nodes_[0].box.lo).norm()) *gradient = normal.normalized();
    else *gradient = inside ? Vec3(-d / n) : Vec3(d / n);
  }
  const double dist = std::sqrt(best2);
  return inside ? -dist : dist;
}

Vec3 MeshShape::distance_gradient(const Vec3& p) const {
  Vec3 g;
  signed_distance_within(p, 1e150, &g);
  return g;
}

double MeshShape::support(const Vec3& d) const {
  double s = -std::numeric_limits<double>::infinity();
  for (const Vec3& v : mesh_.vertices) s = std::max(s, d.dot(v));
  return s;
}

std::string MeshShape::describe() const {
  return "mesh " + name_ + " (" + std::to_string(mesh_.vertices.size()) + " vertices, " + std::to_string(mesh_.faces.size()) +
         " faces)";
}

}  // namespace leap::body
