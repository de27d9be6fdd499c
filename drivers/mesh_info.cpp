#include "mesh_info.hpp"

#include <Eigen/Eigenvalues>
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <stdexcept>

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

namespace {

// Little-endian, as STL stores them, whatever the host's byte order.
void put_u32(std::string& bytes, std::uint32_t v) {
  for (int k = 0; k < 4; ++k) bytes.push_back(char((v >> (8 * k)) & 0xffu));
}

void put_f32(std::string& bytes, double v) {
  const float f = float(v);
  std::uint32_t u = 0;
  static_assert(sizeof f == sizeof u);
  std::memcpy(&u, &f, sizeof u);
  put_u32(bytes, u);
}

// "value  target ...  ok" or "OUT OF RANGE".
std::string verdict(bool ok) { return ok ? "ok" : "OUT OF RANGE"; }

}  // namespace

void write_binary_stl(const body::TriangleMesh& mesh, const std::filesystem::path& file, const std::string& header) {
  constexpr std::size_t header_bytes = 80, triangle_bytes = 50;
  if (header.size() > header_bytes || header.rfind("solid", 0) == 0)
    throw std::invalid_argument("write_binary_stl: the header must be at most 80 characters and not start with \"solid\"");
  if (mesh.faces.size() > std::numeric_limits<std::uint32_t>::max())
    throw std::runtime_error(file.string() + ": too many triangles for STL's uint32 count");
  std::string bytes = header;
  bytes.resize(header_bytes, '\0');
  bytes.reserve(header_bytes + 4 + triangle_bytes * mesh.faces.size());
  put_u32(bytes, std::uint32_t(mesh.faces.size()));
  for (const auto& f : mesh.faces) {
    const body::Vec3 &a = mesh.vertices[std::size_t(f[0])], &b = mesh.vertices[std::size_t(f[1])],
                     &c = mesh.vertices[std::size_t(f[2])];
    const body::Vec3 n = (b - a).cross(c - a).normalized();  // zero for a zero-area triangle
    for (const body::Vec3* p : {&n, &a, &b, &c})
      for (int k = 0; k < 3; ++k) put_f32(bytes, (*p)[k]);
    bytes.append(2, '\0');  // attribute byte count
  }
  std::ofstream o(file, std::ios::binary);
  o.write(bytes.data(), std::streamsize(bytes.size()));
  if (!o) throw std::runtime_error(file.string() + ": cannot write");
}

int mesh_dolphin(const body::DolphinOptions& options, const std::filesystem::path& file, std::ostream& out,
                 std::ostream& err) {
  namespace lb = leap::body;
  const auto start = std::chrono::steady_clock::now();
  const lb::SectionedMesh dolphin = lb::make_dolphin(options);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  write_binary_stl(dolphin.mesh, file, fmt::format("LEAP parametric dolphin, L = {:g} m", options.length));
  out << fmt::format("dolphin: L = {:g} m, {} stations x {} around, generated in {:.0f} ms, written to {}\n",
                     options.length, options.stations, options.around, ms, file.string());
  const int status = mesh_info(file, 1.0, 1000.0, out, err);
  if (status != 0) return status;

  const lb::DolphinMeasures r = lb::measure_dolphin(dolphin);
  const double L = dolphin.length;
  // The paper's body, scaled to this length (the shape is fixed in units of L).
  const double volume_target = lb::kDolphinPaperVolume * std::pow(L / lb::kDolphinPaperLength, 3);
  const double volume_error = r.volume / volume_target - 1;
  constexpr double water = 1000.0;                // kg/m^3, the paper's density (sec. 3.1)
  constexpr double volume_tolerance = 0.03;       // LEAP's tolerance: within 3%
  const auto range = [](const lb::DolphinRange& t) { return fmt::format("{:g}-{:g}", t.lo, t.hi); };
  out << "dolphin shape (sources: validation/dolphin_geometry/README.md):\n";
  out << fmt::format("  length: {:g} m\n", L);
  out << fmt::format("  volume: {:.6g} m^3, mass {:.6g} kg at {:g} kg/m^3; target {:.6g} m^3 (316 kg at 3 m, the paper "
                     "sec. 3.1, times (L / 3 m)^3) within 3%: {:+.2f}%  {}\n",
                     r.volume, water * r.volume, water, volume_target, 100 * volume_error,
                     verdict(std::abs(volume_error) <= volume_tolerance));
  out << fmt::format("  fineness ratio L / max diameter: {:.3f}; target {} (Fish & Rohr 1999)  {}\n", r.fineness,
                     range(lb::kDolphinFineness), verdict(lb::kDolphinFineness.contains(r.fineness)));
  out << fmt::format("  thickest section: {:.4g} m = {:.3f} L; target {} L (Fish & Rohr 1999)  {}\n", r.thickest_station,
                     r.thickest_station / L, range(lb::kDolphinThickestStation),
                     verdict(lb::kDolphinThickestStation.contains(r.thickest_station / L)));
  out << fmt::format("  tail stock height / width over {} L: at least {:.2f}; target >= {:g} (laterally compressed, "
                     "Fish & Rohr 1999)  {}\n",
                     range(lb::kDolphinTailStock), r.tail_stock_ratio, lb::kDolphinTailStockMinRatio,
                     verdict(r.tail_stock_ratio >= lb::kDolphinTailStockMinRatio));
  out << fmt::format("  fluke span: {:.4g} m = {:.3f} L; target {} L (Fish 1998)  {}\n", r.fluke_span, r.fluke_span / L,
                     range(lb::kDolphinFlukeSpan), verdict(lb::kDolphinFlukeSpan.contains(r.fluke_span / L)));
  out << fmt::format("  fluke aspect ratio: {:.2f}; target {} (Fish 1998)  {}\n", r.fluke_aspect_ratio,
                     range(lb::kDolphinFlukeAspectRatio), verdict(lb::kDolphinFlukeAspectRatio.contains(r.fluke_aspect_ratio)));
  out << fmt::format("  fluke thickness at half the semi-span: {:.3g} m = {:.4f} L; target <= {:g} L  {}\n",
                     r.fluke_thickness, r.fluke_thickness / L, lb::kDolphinFlukeMaxThickness,
                     verdict(r.fluke_thickness / L <= lb::kDolphinFlukeMaxThickness));
  out << fmt::format("  dorsal fin height: {:.3g} m = {:.3f} L; target {} L  {}\n", r.dorsal_fin_height,
                     r.dorsal_fin_height / L, range(lb::kDolphinDorsalFinHeight),
                     verdict(lb::kDolphinDorsalFinHeight.contains(r.dorsal_fin_height / L)));
  out << fmt::format("  flipper reach from the body: {:.3g} m = {:.3f} L; target {} L  {}\n", r.flipper_reach,
                     r.flipper_reach / L, range(lb::kDolphinFlipperReach),
                     verdict(lb::kDolphinFlipperReach.contains(r.flipper_reach / L)));
  return 0;
}

}  // namespace leap::drivers
