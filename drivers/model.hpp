#pragma once
// The physics a case runs, behind one interface for the time loop: the single-phase LBM, or water
// and air (phase field + velocity-based hydrodynamics). Chosen once from the case file.
#include <filesystem>
#include <array>
#include <memory>
#include <optional>
#include <string>

#include "case_spec.hpp"
#include "lbm/single_phase.hpp"
#include "units.hpp"

namespace leap::drivers {

class Model {
 public:
  virtual ~Model() = default;
  virtual void step() = 0;
  // Fields at the current time level, lattice units (phi only for two-phase models).
  virtual void fields(lbm::FlowField& out) = 0;
  virtual std::size_t cells() const = 0;
  virtual std::string description() const = 0;
  // What the initialisation did beyond the case file's fields (printed before the run), or "".
  virtual std::string start_note() const { return ""; }
  // Models with an immersed body: its outputs (body.csv, events.csv) go to this directory.
  virtual void open_outputs(const std::filesystem::path& /*dir*/) {}
  // Called at each output of the time series.
  virtual void write_series(long /*step*/, double /*time*/) {}
  // The "body" object of summary.json, or "" when there is none.
  virtual std::string body_summary() const { return ""; }
  // With a body: its centre of mass (m) and its first event (time, level, axis), if it happened.
  struct BodyReference {
    std::array<double, 3> position{0, 0, 0};
    bool event = false;
    double event_time = 0, event_level = 0;
    double volume_cells = 0;  // the body's volume on the grid (sum of the volume fraction)
    int event_axis = 1;
  };
  virtual std::optional<BodyReference> body_reference() const { return std::nullopt; }
  // A blow-up the model detected itself (a body leaving the domain), or "".
  virtual std::string failure() const { return ""; }
};

std::unique_ptr<Model> make_model(const CaseSpec& c, const Conversion& v);

// The case's six faces in lattice units (types, and wall velocities converted with u).
lbm::Faces lattice_faces(const CaseSpec& c, const Units& u);

// Signed distance (m, positive inside the water) of the initial water region at x.
double water_distance(const TwoPhaseSpec& tp, const std::array<double, 3>& x);

// The two-phase factory per hydrodynamic lattice and precision (model_two_phase_*.cpp).
std::unique_ptr<Model> make_two_phase_d3q19_double(const CaseSpec&, const Conversion&);
std::unique_ptr<Model> make_two_phase_d3q19_float(const CaseSpec&, const Conversion&);
std::unique_ptr<Model> make_two_phase_d3q27_double(const CaseSpec&, const Conversion&);
std::unique_ptr<Model> make_two_phase_d3q27_float(const CaseSpec&, const Conversion&);
// The D3Q27 phase field ([interface] lattice = "D3Q27"): D3Q27 hydrodynamics, double only.
std::unique_ptr<Model> make_two_phase_q27_d3q27_double(const CaseSpec&, const Conversion&);

}  // namespace leap::drivers
