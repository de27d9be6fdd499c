#include "checkpoint.hpp"

#include <fcntl.h>
#include <hdf5.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <fmt/format.h>
#include <stdexcept>

#include "lbm/state.hpp"
#include "toml_reader.hpp"

namespace leap::drivers {

namespace {

// HDF5 prints its error stack itself by default; here every failure becomes one exception naming
// the file and the object.
struct QuietHdf5 {
  H5E_auto2_t func = nullptr;
  void* data = nullptr;
  QuietHdf5() {
    H5Eget_auto2(H5E_DEFAULT, &func, &data);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~QuietHdf5() { H5Eset_auto2(H5E_DEFAULT, func, data); }
};

// An HDF5 group, closed when it goes out of scope (also on an exception: a group left open when its
// file closes makes the library's exit handler crash).
class Group {
 public:
  explicit Group(hid_t id) : id_(id) {}
  ~Group() {
    if (id_ >= 0) H5Gclose(id_);
  }
  Group(const Group&) = delete;
  Group& operator=(const Group&) = delete;
  hid_t id() const { return id_; }

 private:
  hid_t id_;
};

// The checkpoint's datasets: every array and value of the state, 1-D, in groups /case, /run, /state.
class H5Archive final : public lbm::StateArchive {
 public:
  H5Archive(hid_t group, bool writing, std::string file) : group_(group), writing_(writing), file_(std::move(file)) {}

  void array(const std::string& name, double* data, std::size_t n) override { rw(name, H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, data, n); }
  void array(const std::string& name, float* data, std::size_t n) override { rw(name, H5T_NATIVE_FLOAT, H5T_IEEE_F32LE, data, n); }
  void vector(const std::string& name, std::vector<double>& v) override {
    if (!writing_) v.resize(stored_size(name));
    array(name, v.data(), v.size());
  }
  void value(const std::string& name, long& v) override {
    std::int64_t x = v;
    rw(name, H5T_NATIVE_INT64, H5T_STD_I64LE, &x, 1);
    v = long(x);
  }
  void value(const std::string& name, double& v) override { array(name, &v, 1); }
  bool restoring() const override { return !writing_; }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    if (writing_) throw std::runtime_error(fmt::format("cannot write checkpoint {}: {}", file_, what));  // the .tmp file
    throw CaseError(fmt::format("checkpoint {}: {}", file_, what));
  }
  std::size_t stored_size(const std::string& name) const {
    const hid_t set = H5Dopen2(group_, name.c_str(), H5P_DEFAULT);
    if (set < 0) fail("no dataset " + name + " (not a checkpoint of this model?)");
    const hid_t space = H5Dget_space(set);
    hsize_t n = 0;
    H5Sget_simple_extent_dims(space, &n, nullptr);
    H5Sclose(space);
    H5Dclose(set);
    return std::size_t(n);
  }
  void rw(const std::string& name, hid_t mem_type, hid_t file_type, void* data, std::size_t n) {
    if (writing_) {
      const hsize_t dims = n;
      const hid_t space = H5Screate_simple(1, &dims, nullptr);
      const hid_t set = H5Dcreate2(group_, name.c_str(), file_type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
      const bool ok = set >= 0 && (n == 0 || H5Dwrite(set, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) >= 0);
      if (set >= 0) H5Dclose(set);
      H5Sclose(space);
      if (!ok) fail("writing " + name + " failed (disk full or not writable?)");
      return;
    }
    const std::size_t stored = stored_size(name);
    if (stored != n) fail(fmt::format("{} holds {} values, the case needs {}", name, stored, n));
    const hid_t set = H5Dopen2(group_, name.c_str(), H5P_DEFAULT);
    const bool ok = n == 0 || H5Dread(set, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) >= 0;
    H5Dclose(set);
    if (!ok) fail("reading " + name + " failed");
  }

  hid_t group_;
  bool writing_;
  std::string file_;
};

// Counts the bytes a state would take (the free-space check before a checkpoint is written).
class SizeArchive final : public lbm::StateArchive {
 public:
  void array(const std::string&, double*, std::size_t n) override { bytes += 8.0 * double(n); }
  void array(const std::string&, float*, std::size_t n) override { bytes += 4.0 * double(n); }
  void vector(const std::string&, std::vector<double>& v) override { bytes += 8.0 * double(v.size()); }
  void value(const std::string&, long&) override { bytes += 8; }
  void value(const std::string&, double&) override { bytes += 8; }
  bool restoring() const override { return false; }
  double bytes = 0;
};

// f(archive) on the group `id` (opened or created by the caller), closed afterwards on every path.
template <class F>
void in_group(hid_t id, bool writing, const std::string& file, F f) {
  const Group g(id);
  H5Archive a(g.id(), writing, file);
  f(a);
}

// The run loop's state and the case's identity, through the same archive (so write and read agree).
void run_state(H5Archive& a, RunLoopState& r) {
  a.value("step", r.step);
  a.value("time", r.time);
  a.value("mass0", r.mass0);
  a.value("phase_volume0", r.phase_volume0);
  std::vector<double> steps, times;
  for (const auto& [s, t] : r.snapshots) {
    steps.push_back(double(s));
    times.push_back(t);
  }
  a.array("pinch_off", r.pinch_off.data(), r.pinch_off.size());
  a.vector("snapshot_steps", steps);
  a.vector("snapshot_times", times);
  r.snapshots.clear();
  for (std::size_t k = 0; k < std::min(steps.size(), times.size()); ++k) r.snapshots.emplace_back(long(steps[k]), times[k]);
}

void case_state(H5Archive& a, CheckpointCase& c) {
  a.text("grid", c.grid);
  a.text("lattice", c.lattice);
  a.text("precision", c.precision);
  a.text("model", c.model);
  a.text("body", c.body);
  a.value("dx", c.dx);
  a.value("dt", c.dt);
}

std::string file_name(long step) { return fmt::format("checkpoint_{:010d}.h5", step); }

// The complete checkpoints in DIR (no temporary files), oldest first.
std::vector<std::filesystem::path> checkpoints_in(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> v;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    const std::string n = e.path().filename().string();
    if (n.rfind("checkpoint_", 0) == 0 && e.path().extension() == ".h5") v.push_back(e.path());
  }
  std::sort(v.begin(), v.end());
  return v;
}

void sync_path(const std::filesystem::path& p, bool directory) {
  const int fd = ::open(p.c_str(), directory ? O_RDONLY | O_DIRECTORY : O_RDONLY);
  if (fd < 0) throw std::runtime_error("cannot open " + p.string() + " to flush it");
  const int rc = ::fsync(fd);
  ::close(fd);
  if (rc != 0) throw std::runtime_error("cannot flush " + p.string() + " to disk");
}

}  // namespace

CheckpointCase checkpoint_case(const CaseSpec& c, const Units& u, const Model& m) {
  CheckpointCase k;
  k.grid = fmt::format("{} x {} x {}", c.cells[0], c.cells[1], c.cells[2]);
  k.lattice = lbm::lattice_name(c.lattice);
  if (c.two_phase) k.lattice = c.two_phase->phase_lattice + " + " + k.lattice;
  k.precision = lbm::precision_name(c.precision);
  k.model = m.description();
  k.body = c.body ? c.body->shape_name : "none";
  k.dx = u.dx;
  k.dt = u.dt;
  return k;
}

std::filesystem::path write_checkpoint(const std::filesystem::path& dir, const CheckpointCase& c, const RunLoopState& r,
                                       Model& m, int keep) {
  const QuietHdf5 quiet;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create the checkpoint directory " + dir.string() + ": " + ec.message());
  const std::filesystem::path final_path = dir / file_name(r.step), tmp = dir / (file_name(r.step) + ".tmp");
  // Room for it first: HDF5 does not recover from a write that fails half-way (an object left
  // open after a failed close crashed its exit handler, measured on a full tmpfs). The estimate:
  // the state's bytes, 2% and 64 kB for the run's state and HDF5's metadata (a 512-cell case's
  // file: 6% over its state's bytes, measured).
  {
    SizeArchive size;
    m.state(size);
    const double need = 1.02 * (size.bytes + double(r.snapshots.size()) * 16) + 65536;
    struct statvfs fs {};
    if (::statvfs(dir.c_str(), &fs) == 0 && double(fs.f_bavail) * double(fs.f_frsize) < need)
      throw std::runtime_error(fmt::format("cannot write checkpoint {}: it needs {:.3g} MB, the disk has {:.3g} MB free",
                                           final_path.string(), need / 1e6, double(fs.f_bavail) * double(fs.f_frsize) / 1e6));
  }
  // Strong close: closing the file closes whatever a failed write left open in it.
  const hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
  H5Pset_fclose_degree(fapl, H5F_CLOSE_STRONG);
  const hid_t file = H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl);
  H5Pclose(fapl);
  if (file < 0) throw std::runtime_error("cannot create checkpoint " + tmp.string() + " (directory not writable?)");
  try {
    const auto group = [&](const char* name) {
      const hid_t g = H5Gcreate2(file, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
      if (g < 0) throw std::runtime_error(fmt::format("cannot write checkpoint {}: group {}", tmp.string(), name));
      return g;
    };
    CheckpointCase cc = c;
    RunLoopState rr = r;
    in_group(group("case"), true, tmp.string(), [&](H5Archive& a) { case_state(a, cc); });
    in_group(group("run"), true, tmp.string(), [&](H5Archive& a) { run_state(a, rr); });
    in_group(group("state"), true, tmp.string(), [&](H5Archive& a) { m.state(a); });
    if (H5Fflush(file, H5F_SCOPE_GLOBAL) < 0) throw std::runtime_error("cannot write checkpoint " + tmp.string() + ": flush failed");
    if (H5Fclose(file) < 0) {
      std::filesystem::remove(tmp, ec);
      throw std::runtime_error("cannot write checkpoint " + tmp.string() + ": closing failed (disk full?)");
    }
  } catch (...) {
    H5Fclose(file);
    std::filesystem::remove(tmp, ec);
    throw;
  }
  try {
    sync_path(tmp, false);
  } catch (...) {
    std::filesystem::remove(tmp, ec);
    throw;
  }
  std::filesystem::rename(tmp, final_path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error("cannot rename " + tmp.string() + " to " + final_path.string());
  }
  sync_path(dir, true);
  std::vector<std::filesystem::path> all = checkpoints_in(dir);
  for (std::size_t k = 0; k + std::size_t(std::max(keep, 1)) < all.size(); ++k) std::filesystem::remove(all[k], ec);
  return final_path;
}

std::filesystem::path find_checkpoint(const std::filesystem::path& dir, const std::string& which) {
  if (which != "latest") {
    if (!std::filesystem::is_regular_file(which)) throw CaseError("--restart " + which + ": no such checkpoint file");
    return which;
  }
  const auto all = checkpoints_in(dir);
  if (all.empty()) throw CaseError("--restart latest: no checkpoint in " + dir.string());
  return all.back();
}

RunLoopState read_checkpoint(const std::filesystem::path& file, const CheckpointCase& expect, Model& m) {
  const QuietHdf5 quiet;
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) throw CaseError("checkpoint " + file.string() + ": not readable as HDF5");
  RunLoopState r;
  try {
    const auto group = [&](const char* name) {
      const hid_t g = H5Gopen2(f, name, H5P_DEFAULT);
      if (g < 0) throw CaseError(fmt::format("checkpoint {}: no group {} (not a LEAP checkpoint?)", file.string(), name));
      return g;
    };
    CheckpointCase got;
    in_group(group("case"), false, file.string(), [&](H5Archive& a) { case_state(a, got); });
    const auto differ = [&](const char* what, const std::string& a, const std::string& b) {
      if (a != b)
        throw CaseError(fmt::format("checkpoint {} does not match the case: {} {} in the checkpoint, {} in the case",
                                    file.string(), what, a, b));
    };
    differ("grid", got.grid, expect.grid);
    differ("lattice", got.lattice, expect.lattice);
    differ("precision", got.precision, expect.precision);
    differ("model", got.model, expect.model);
    differ("body", got.body, expect.body);
    differ("dx", fmt::format("{:.17g} m", got.dx), fmt::format("{:.17g} m", expect.dx));
    differ("time step", fmt::format("{:.17g} s", got.dt), fmt::format("{:.17g} s", expect.dt));
    in_group(group("run"), false, file.string(), [&](H5Archive& a) { run_state(a, r); });
    in_group(group("state"), false, file.string(), [&](H5Archive& a) { m.state(a); });
  } catch (...) {
    H5Fclose(f);
    throw;
  }
  H5Fclose(f);
  return r;
}

}  // namespace leap::drivers
