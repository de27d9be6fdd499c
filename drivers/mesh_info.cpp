#include "mesh_info.hpp"

#include <Eigen/Eigenvalues>
#include <fmt/format.h>

#include "body/mesh.hpp"

namespace leap::drivers {

int mesh_info(const std::filesystem::path& file, double scale, double density, std::ostream& out, std::ostream& err) {
  namespace lb = leap::body;
  lb::TriangleMesh m;
  try {
    m = lb::load_mesh(file, scale);
  } catch (const lb::MeshError& e) {
    err << "leap: error: " << e.what() << "\n";
    return 1;
  }
  const lb::MeshTopology t = lb::mesh_topology(m);
  lb::Aabb box;
  for (const auto& v : m.vertices) box.add(v);
  out << fmt::format("mesh: {} (scale {:g})\n", file.string(), scale);
  out << fmt::format("vertices: {}  faces: {}  edges: {}  components: {}\n", t.vertices, t.faces, t.edges, t.components);
  out << fmt::format("boundary edges: {}  non-manifold edges: {}  misoriented edges: {}  degenerate faces: {}\n",
                     t.boundary_edges, t.non_manifold_edges, t.misoriented_edges, t.degenerate_faces);
  out << fmt::format("watertight: {}  consistently oriented: {}  Euler characteristic: {}\n", t.watertight() ? "yes" : "no",
                     t.oriented() ? "yes" : "no", t.euler_characteristic());
  out << fmt::format("bounding box: [{:.6g}, {:.6g}, {:.6g}] to [{:.6g}, {:.6g}, {:.6g}] m\n", box.lo.x(), box.lo.y(),
                     box.lo.z(), box.hi.x(), box.hi.y(), box.hi.z());
  std::string note;
  try {
    lb::require_closed(m, file.string(), &note);
  } catch (const lb::MeshError& e) {
    err << "leap: error: " << e.what() << "\n";
    return 1;
  }
  if (!note.empty()) out << "note: " << note << "\n";
  const lb::MassProperties mp = lb::mesh_mass_properties(m);
  const Eigen::Matrix3d J = density * mp.inertia;
  out << fmt::format("volume: {:.9g} m^3\n", mp.volume);
  out << fmt::format("centre of mass: [{:.9g}, {:.9g}, {:.9g}] m (uniform density)\n", mp.centroid.x(), mp.centroid.y(),
                     mp.centroid.z());
  out << fmt::format("at density {:g} kg/m^3: mass {:.9g} kg, inertia about the centre of mass (kg m^2, mesh axes):\n",
                     density, density * mp.volume);
  for (int i = 0; i < 3; ++i) out << fmt::format("  [{:14.7e} {:14.7e} {:14.7e}]\n", J(i, 0), J(i, 1), J(i, 2));
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(J);
  out << fmt::format("principal moments: {:.7e} {:.7e} {:.7e} kg m^2\n", es.eigenvalues()[0], es.eigenvalues()[1],
                     es.eigenvalues()[2]);
  return 0;
}

}  // namespace leap::drivers
