#include "output.hpp"

#include <hdf5.h>

#include <cmath>
#include <cstdio>
#include <fmt/format.h>
#include <iostream>
#include <stdexcept>

namespace leap::drivers {

namespace {

void h5_check(herr_t e, const std::string& what) {
  if (e < 0) throw std::runtime_error("HDF5: " + what + " failed");
}

// A (nz, ny, nx[, comps]) dataset written one z plane at a time from fill(z, plane), so that an
// output needs a plane's buffer, not a field's (peak memory).
template <class Fill>
void write_planes(hid_t file, const char* name, const lbm::FlowField& f, int comps, Fill fill) {
  const hsize_t plane = hsize_t(f.nx) * hsize_t(f.ny) * hsize_t(comps);
  const hsize_t dims[4] = {hsize_t(f.nz), hsize_t(f.ny), hsize_t(f.nx), hsize_t(comps)};
  const int rank = comps > 1 ? 4 : 3;
  hid_t space = H5Screate_simple(rank, dims, nullptr);
  hid_t set = H5Dcreate2(file, name, H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (set < 0) throw std::runtime_error(std::string("HDF5: cannot create dataset ") + name);
  hid_t mem = H5Screate_simple(1, &plane, nullptr);
  std::vector<double> buf(plane);
  for (int z = 0; z < f.nz; ++z) {
    fill(z, buf.data());
    const hsize_t start[4] = {hsize_t(z), 0, 0, 0}, count[4] = {1, dims[1], dims[2], dims[3]};
    h5_check(H5Sselect_hyperslab(space, H5S_SELECT_SET, start, nullptr, count, nullptr), name);
    h5_check(H5Dwrite(set, H5T_NATIVE_DOUBLE, mem, space, H5P_DEFAULT, buf.data()), name);
  }
  H5Sclose(mem);
  H5Dclose(set);
  H5Sclose(space);
}

void write_attribute(hid_t obj, const char* name, double v) {
  hid_t space = H5Screate(H5S_SCALAR);
  hid_t a = H5Acreate2(obj, name, H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT);
  h5_check(H5Awrite(a, H5T_NATIVE_DOUBLE, &v), name);
  H5Aclose(a);
  H5Sclose(space);
}

std::string xml_escape(const std::string& s) {
  std::string o;
  for (char ch : s) {
    switch (ch) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      default: o += ch;
    }
  }
  return o;
}

}  // namespace

FieldWriter::FieldWriter(std::filesystem::path out_dir, const CaseSpec& c, const Units& u)
    : dir_(std::move(out_dir)), xdmf_(dir_ / "fields.xdmf"), case_(c), units_(u) {
  std::filesystem::create_directories(dir_ / "fields");
}

std::filesystem::path FieldWriter::write(long step, double time, const lbm::FlowField& f, const body::TriangleMesh* surface) {
  const std::string rel = fmt::format("fields/fields_{:08d}.h5", step);
  const std::filesystem::path path = dir_ / rel;
  hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (file < 0) throw std::runtime_error("HDF5: cannot create " + path.string());
  const std::size_t plane = std::size_t(f.nx) * std::size_t(f.ny);
  const auto scalar = [&](const char* set, const std::vector<double>& v, auto to_si) {
    write_planes(file, set, f, 1, [&](int z, double* b) {
      const double* src = v.data() + std::size_t(z) * plane;
      for (std::size_t k = 0; k < plane; ++k) b[k] = to_si(src[k]);
    });
  };
  for (const std::string& name : case_.fields) {
    if (name == "density") {
      scalar("density", f.rho, [&](double x) { return units_.density_to_si(x); });
    } else if (name == "pressure") {
      scalar("pressure", f.p, [&](double x) { return units_.pressure_to_si(x); });
    } else if (name == "phase") {
      scalar("phase", f.phi, [](double x) { return x; });
    } else if (name == "velocity") {
      write_planes(file, "velocity", f, 3, [&](int z, double* b) {
        const std::size_t o = std::size_t(z) * plane;
        for (std::size_t k = 0; k < plane; ++k) {
          b[3 * k] = units_.velocity_to_si(f.ux[o + k]);
          b[3 * k + 1] = units_.velocity_to_si(f.uy[o + k]);
          b[3 * k + 2] = units_.velocity_to_si(f.uz[o + k]);
        }
      });
    }
  }
  if (surface) {
    surface_vertices_ = surface->vertices.size();
    surface_triangles_ = surface->faces.size();
    std::vector<double> xyz;
    xyz.reserve(3 * surface_vertices_);
    for (const body::Vec3& v : surface->vertices) xyz.insert(xyz.end(), {v[0], v[1], v[2]});
    std::vector<int> tri;
    tri.reserve(3 * surface_triangles_);
    for (const auto& t : surface->faces) tri.insert(tri.end(), {t[0], t[1], t[2]});
    const hsize_t dv[2] = {hsize_t(surface_vertices_), 3}, dt[2] = {hsize_t(surface_triangles_), 3};
    hid_t sv = H5Screate_simple(2, dv, nullptr), st = H5Screate_simple(2, dt, nullptr);
    hid_t v = H5Dcreate2(file, "body_vertices", H5T_IEEE_F64LE, sv, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    hid_t t = H5Dcreate2(file, "body_triangles", H5T_STD_I32LE, st, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    if (v < 0 || t < 0) throw std::runtime_error("HDF5: cannot create the body surface in " + path.string());
    h5_check(H5Dwrite(v, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, xyz.data()), "body_vertices");
    h5_check(H5Dwrite(t, H5T_NATIVE_INT, H5S_ALL, H5S_ALL, H5P_DEFAULT, tri.data()), "body_triangles");
    H5Dclose(v);
    H5Dclose(t);
    H5Sclose(sv);
    H5Sclose(st);
  }
  write_attribute(file, "time", time);
  write_attribute(file, "step", double(step));
  write_attribute(file, "dx", units_.dx);
  if (H5Fclose(file) < 0) throw std::runtime_error("HDF5: cannot write " + path.string() + " (disk full?)");
  snapshots_.push_back({step, time, rel, surface != nullptr});
  write_xdmf();
  return path;
}

void FieldWriter::write_xdmf() const {
  const auto& c = case_;
  const int nx = c.cells[0], ny = c.cells[1], nz = c.cells[2];
  std::string s = "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n<Xdmf Version=\"2.0\">\n <Domain>\n";
  s += "  <Grid Name=\"" + xml_escape(c.name) + "\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const Snapshot& sn : snapshots_) {
    if (sn.surface) {  // the grid and the body surface at this time
      s += fmt::format("   <Grid Name=\"step_{}\" GridType=\"Collection\" CollectionType=\"Spatial\">\n    <Time Value=\"{:.17g}\"/>\n",
                       sn.step, sn.time);
      s += "   <Grid Name=\"body\" GridType=\"Uniform\">\n";
      s += fmt::format("    <Topology TopologyType=\"Triangle\" NumberOfElements=\"{}\">\n", surface_triangles_);
      s += fmt::format("     <DataItem Dimensions=\"{} 3\" NumberType=\"Int\" Precision=\"4\" Format=\"HDF\">{}:/body_triangles</DataItem>\n",
                       surface_triangles_, sn.file);
      s += "    </Topology>\n    <Geometry GeometryType=\"XYZ\">\n";
      s += fmt::format("     <DataItem Dimensions=\"{} 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">{}:/body_vertices</DataItem>\n",
                       surface_vertices_, sn.file);
      s += "    </Geometry>\n   </Grid>\n";
      s += fmt::format("   <Grid Name=\"fluid\" GridType=\"Uniform\">\n");
    } else {
      s += fmt::format("   <Grid Name=\"step_{}\" GridType=\"Uniform\">\n    <Time Value=\"{:.17g}\"/>\n", sn.step, sn.time);
    }
    // 3DCoRectMesh lists node counts and origin/spacing in z, y, x order.
    s += fmt::format("    <Topology TopologyType=\"3DCoRectMesh\" Dimensions=\"{} {} {}\"/>\n", nz + 1, ny + 1, nx + 1);
    s += "    <Geometry GeometryType=\"ORIGIN_DXDYDZ\">\n";
    s += fmt::format("     <DataItem Dimensions=\"3\" NumberType=\"Float\" Precision=\"8\" Format=\"XML\">{:.17g} {:.17g} {:.17g}</DataItem>\n",
                     c.origin[2], c.origin[1], c.origin[0]);
    s += fmt::format("     <DataItem Dimensions=\"3\" NumberType=\"Float\" Precision=\"8\" Format=\"XML\">{:.17g} {:.17g} {:.17g}</DataItem>\n",
                     c.dx, c.dx, c.dx);
    s += "    </Geometry>\n";
    for (const std::string& name : c.fields) {
      const bool vec = name == "velocity";
      s += fmt::format("    <Attribute Name=\"{}\" AttributeType=\"{}\" Center=\"Cell\">\n", name, vec ? "Vector" : "Scalar");
      s += fmt::format("     <DataItem Dimensions=\"{} {} {}{}\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">{}:/{}</DataItem>\n",
                       nz, ny, nx, vec ? " 3" : "", sn.file, name);
      s += "    </Attribute>\n";
    }
    s += "   </Grid>\n";
    if (sn.surface) s += "   </Grid>\n";
  }
  s += "  </Grid>\n </Domain>\n</Xdmf>\n";
  const std::filesystem::path tmp = xdmf_.string() + ".tmp";
  {
    std::ofstream o(tmp);
    o << s;
    if (!o.flush()) {
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      throw std::runtime_error("cannot write " + tmp.string() + " (disk full or not writable?)");
    }
  }
  std::filesystem::rename(tmp, xdmf_);
}

std::vector<std::pair<long, double>> FieldWriter::snapshots() const {
  std::vector<std::pair<long, double>> v;
  for (const Snapshot& s : snapshots_) v.emplace_back(s.step, s.time);
  return v;
}

void FieldWriter::restore(const std::vector<std::pair<long, double>>& s) {
  snapshots_.clear();
  for (const auto& [step, time] : s)
    snapshots_.push_back({step, time, fmt::format("fields/fields_{:08d}.h5", step), surface_vertices_ > 0});
  write_xdmf();
}

void truncate_rows_after(const std::filesystem::path& file, long last) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("restart: cannot read " + file.string() + " to continue it");
  std::string kept, line;
  bool header = true;
  while (std::getline(in, line)) {
    if (header || line.empty() || line[0] == '#') {
      header = header && (line.empty() || line[0] == '#');
      kept += line + "\n";
      continue;
    }
    if (std::stol(line.substr(0, line.find(','))) > last) break;
    kept += line + "\n";
  }
  in.close();
  std::ofstream out(file, std::ios::trunc);
  out << kept;
  if (!out.flush()) throw std::runtime_error("restart: cannot rewrite " + file.string());
}

SeriesWriter::SeriesWriter(const std::filesystem::path& file, bool two_phase, std::optional<long> after)
    : two_phase_(two_phase) {
  if (after) {
    truncate_rows_after(file, *after);
    out_.open(file, std::ios::app);
    if (!out_) throw std::runtime_error("restart: cannot append to " + file.string());
    return;
  }
  out_.open(file);
  if (!out_) throw std::runtime_error("cannot create " + file.string());
  out_ << "step,time_s,mass_kg,kinetic_energy_J,max_speed_m_s,max_lattice_velocity,mean_velocity_x_m_s,"
          "mean_velocity_y_m_s,mean_velocity_z_m_s"
       << (two_phase ? ",water_volume_m3,phi_min,phi_max,air_components,water_centroid_x_m,water_centroid_y_m,"
                       "water_centroid_z_m,water_velocity_x_m_s,water_velocity_y_m_s,water_velocity_z_m_s\n"
                     : "\n");
}

void SeriesWriter::write(long step, double time, const Diagnostics& d) {
  out_ << fmt::format("{},{:.10g},{:.15g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g}", step, time, d.mass,
                      d.kinetic_energy, d.max_speed, d.max_lattice_velocity, d.mean_velocity[0], d.mean_velocity[1],
                      d.mean_velocity[2]);
  if (two_phase_)
    out_ << fmt::format(",{:.15g},{:.10g},{:.10g},{},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g}", d.phase_volume, d.phi_min,
                        d.phi_max, d.air_components.size(), d.water_centroid[0], d.water_centroid[1], d.water_centroid[2],
                        d.water_velocity[0], d.water_velocity[1], d.water_velocity[2]);
  out_ << "\n";
  if (!out_.flush()) throw std::runtime_error("cannot write the time series (series.csv): disk full or not writable?");
}

Log::Log(const std::filesystem::path& file, bool append) : out_(file, append ? std::ios::app : std::ios::out) {}

void Log::print(const std::string& s) {
  std::cout << s << std::flush;
  out_ << s << std::flush;
}

std::string json_string(const std::string& s) {
  std::string o = "\"";
  for (char ch : s) {
    if (ch == '"' || ch == '\\') o += '\\', o += ch;
    else if (ch == '\n') o += "\\n";
    else if (static_cast<unsigned char>(ch) < 0x20) o += fmt::format("\\u{:04x}", int(ch));
    else o += ch;
  }
  return o + "\"";
}

JsonObject& JsonObject::add(const std::string& k, double v) {
  items_.emplace_back(k, std::isfinite(v) ? fmt::format("{:.17g}", v) : "null");
  return *this;
}
JsonObject& JsonObject::add(const std::string& k, long v) {
  items_.emplace_back(k, std::to_string(v));
  return *this;
}
JsonObject& JsonObject::add(const std::string& k, const std::string& v) {
  items_.emplace_back(k, json_string(v));
  return *this;
}
JsonObject& JsonObject::add(const std::string& k, bool v) {
  items_.emplace_back(k, v ? "true" : "false");
  return *this;
}
JsonObject& JsonObject::add(const std::string& k, const std::array<double, 3>& v) {
  auto c = [](double x) { return std::isfinite(x) ? fmt::format("{:.9g}", x) : std::string("null"); };
  items_.emplace_back(k, fmt::format("[{}, {}, {}]", c(v[0]), c(v[1]), c(v[2])));
  return *this;
}
JsonObject& JsonObject::add_raw(const std::string& k, const std::string& json) {
  items_.emplace_back(k, json);
  return *this;
}

std::string JsonObject::str(int indent) const {
  const std::string pad(std::size_t(indent + 2), ' '), end(std::size_t(indent), ' ');
  std::string s = "{\n";
  for (std::size_t i = 0; i < items_.size(); ++i)
    s += pad + json_string(items_[i].first) + ": " + items_[i].second + (i + 1 < items_.size() ? ",\n" : "\n");
  return s + end + "}";
}

}  // namespace leap::drivers
