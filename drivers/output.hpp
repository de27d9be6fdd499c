#pragma once
// What a run writes: HDF5 field snapshots indexed by one XDMF file (ParaView: File > Open >
// fields.xdmf, "Xdmf Reader"), the CSV time series, summary.json and the log.
#include <filesystem>

#include "body/mesh.hpp"
#include <fstream>
#include <optional>
#include <utility>
#include <array>
#include <string>
#include <vector>

#include "case_spec.hpp"
#include "diagnostics.hpp"
#include "units.hpp"

namespace leap::drivers {

class FieldWriter {
 public:
  FieldWriter(std::filesystem::path out_dir, const CaseSpec& c, const Units& u);
  // Writes fields/fields_<step>.h5 and rewrites fields.xdmf; returns the HDF5 path. With a body's
  // surface (world frame, m), its vertices and triangles go into the same file, and each step of the
  // XDMF is a spatial collection of the grid and the surface, so that ParaView shows both.
  std::filesystem::path write(long step, double time, const lbm::FlowField& f, const body::TriangleMesh* surface = nullptr);
  // The body surface's vertex and triangle counts (fixed for a run): set before a restart's
  // restore(), whose snapshots then carry the surface.
  void set_surface_size(std::size_t vertices, std::size_t triangles) {
    surface_vertices_ = vertices;
    surface_triangles_ = triangles;
  }
  const std::filesystem::path& xdmf() const { return xdmf_; }
  // The snapshots written so far (step, time), for checkpoints; restore() sets them on a restart.
  std::vector<std::pair<long, double>> snapshots() const;
  void restore(const std::vector<std::pair<long, double>>& s);

 private:
  void write_xdmf() const;
  struct Snapshot {
    long step;
    double time;
    std::string file;  // relative to out_dir
    bool surface = false;
  };
  std::size_t surface_vertices_ = 0, surface_triangles_ = 0;
  std::filesystem::path dir_, xdmf_;
  const CaseSpec& case_;
  Units units_;
  std::vector<Snapshot> snapshots_;
};

// Keeps the header and comment lines of a CSV file and its rows whose first column (the step) is at
// most `last`; drops the rest (a restart: rows a killed run wrote after its checkpoint). Throws
// when the file cannot be read or rewritten.
void truncate_rows_after(const std::filesystem::path& file, long last);

class SeriesWriter {
 public:
  // A new file; or, continuing a run from step `after` (a restart), the file's rows up to that
  // step are kept and the rest dropped (rows a killed run wrote after its last checkpoint).
  SeriesWriter(const std::filesystem::path& file, bool two_phase, std::optional<long> after = std::nullopt);
  void write(long step, double time, const Diagnostics& d);

 private:
  std::ofstream out_;
  bool two_phase_;
};

// A log that tees to the terminal.
class Log {
 public:
  explicit Log(const std::filesystem::path& file, bool append = false);
  void print(const std::string& s);  // line(s), to stdout and the log

 private:
  std::ofstream out_;
};

// Minimal JSON object writer for summary.json.
class JsonObject {
 public:
  JsonObject& add(const std::string& key, double v);
  JsonObject& add(const std::string& key, long v);
  JsonObject& add(const std::string& key, const std::string& v);
  JsonObject& add(const std::string& key, bool v);
  // [a, b, c] to 9 digits; a non-finite component (a blown-up run) as null, so that the file stays JSON.
  JsonObject& add(const std::string& key, const std::array<double, 3>& v);
  JsonObject& add_raw(const std::string& key, const std::string& json);
  std::string str(int indent = 0) const;

 private:
  std::vector<std::pair<std::string, std::string>> items_;
};

std::string json_string(const std::string& s);

}  // namespace leap::drivers
