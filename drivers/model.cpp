#include "model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace leap::drivers {

namespace {

class SinglePhaseModel final : public Model {
 public:
  SinglePhaseModel(const CaseSpec& c, const Conversion& v) {
    const Units& u = v.units;
    lbm::SinglePhaseConfig s;
    s.block = {c.cells[0], c.cells[1], c.cells[2]};
    s.faces = lattice_faces(c, u);
    s.lattice = c.lattice;
    s.collision = c.collision;
    s.precision = c.precision;
    s.omega = v.omega;
    s.trt_magic = c.trt_magic;
    s.omega_bulk = c.bulk_rate;
    // Force density rho a + G with the lattice reference density 1 (weakly compressible limit).
    for (int a = 0; a < 3; ++a) s.force[a] = u.acceleration_to_lattice(c.acceleration[a]) + v.force_density_lattice[a];
    solver_ = lbm::make_single_phase(s);
    solver_->initialize_equilibrium(initial_field(c, u));
  }
  void step() override { solver_->step(); }
  void fields(lbm::FlowField& out) override { solver_->macroscopic(out); }
  void state(lbm::StateArchive& a) override { solver_->state(a); }
  std::size_t cells() const override { return solver_->block().interior_cells(); }
  std::string description() const override { return "single-phase"; }

 private:
  static lbm::FlowField initial_field(const CaseSpec& c, const Units& u) {
    lbm::FlowField f;
    f.resize(c.cells[0], c.cells[1], c.cells[2]);
    std::vector<double>* comp[3] = {&f.ux, &f.uy, &f.uz};
    for (int z = 0; z < f.nz; ++z)
      for (int y = 0; y < f.ny; ++y)
        for (int x = 0; x < f.nx; ++x) {
          const std::size_t k = f.index(x, y, z);
          for (int a = 0; a < 3; ++a) (*comp[a])[k] = u.velocity_to_lattice(c.initial_velocity[a]);
          if (c.shear_wave) {
            const auto& s = *c.shear_wave;
            const int p[3] = {x, y, z};
            const double phase = 2 * std::numbers::pi * s.modes * (p[s.wave_axis] + 0.5) / c.cells[s.wave_axis];
            (*comp[s.velocity_axis])[k] += u.velocity_to_lattice(s.amplitude) * std::sin(phase);
          }
        }
    return f;
  }
  std::unique_ptr<lbm::SinglePhase> solver_;
};

double shape_distance(const ShapeSpec& s, const std::array<double, 3>& x) {
  std::array<double, 3> d{};
  for (int a = 0; a < 3; ++a) d[a] = x[a] - s.point[a];
  switch (s.type) {
    case ShapeSpec::Type::half_space: {
      const double h = d[0] * s.vector[0] + d[1] * s.vector[1] + d[2] * s.vector[2];
      return s.amplitude * std::cos(2 * std::numbers::pi * x[s.along] / s.wavelength) - h;
    }
    case ShapeSpec::Type::sphere: return s.radius - std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    case ShapeSpec::Type::cylinder: {
      const double along = d[0] * s.vector[0] + d[1] * s.vector[1] + d[2] * s.vector[2];
      double r2 = 0;
      for (int a = 0; a < 3; ++a) r2 += std::pow(d[a] - along * s.vector[a], 2);
      return s.radius - std::sqrt(r2);
    }
    case ShapeSpec::Type::box: {
      double outside = 0, inside = -std::numeric_limits<double>::infinity();
      for (int a = 0; a < 3; ++a) {
        const double q = std::max(s.point[a] - x[a], x[a] - s.vector[a]);  // > 0 outside along a
        outside += std::pow(std::max(q, 0.0), 2);
        inside = std::max(inside, q);
      }
      return -(std::sqrt(outside) + std::min(inside, 0.0));
    }
  }
  return 0;
}

}  // namespace

double water_distance(const TwoPhaseSpec& tp, const std::array<double, 3>& x) {
  double d = -std::numeric_limits<double>::infinity();
  for (const ShapeSpec& s : tp.shapes) d = s.subtract ? std::min(d, -shape_distance(s, x)) : std::max(d, shape_distance(s, x));
  return d;
}

CaseSpec one_fluid_as_two_phase(const CaseSpec& c) {
  constexpr double kHuge = 1e30;
  CaseSpec o = c;
  TwoPhaseSpec tp;
  tp.one_fluid = true;
  tp.heavy_density = tp.light_density = c.density;
  tp.heavy_viscosity = tp.light_viscosity = c.kinematic_viscosity;
  tp.surface_tension = 0;
  tp.capillary_start = false;
  tp.velocity_heavy = tp.velocity_light = c.initial_velocity;  // [initial] velocity
  ShapeSpec all;  // water everywhere
  all.type = ShapeSpec::Type::box;
  all.point = {-kHuge, -kHuge, -kHuge};
  all.vector = {kHuge, kHuge, kHuge};
  tp.shapes.push_back(all);
  o.two_phase = tp;
  return o;
}

Conversion one_fluid_as_two_phase(const Conversion& v) {
  Conversion o = v;
  o.nu_light_lattice = v.nu_lattice;
  o.tau_light = v.tau;
  o.rho_light_lattice = 1.0;
  o.sigma_lattice = 0.0;
  return o;
}

std::unique_ptr<Model> make_model(const CaseSpec& c, const Conversion& v) {
  if (!runs_two_phase_kernel(c)) return std::make_unique<SinglePhaseModel>(c, v);
  if (!c.two_phase) return make_model(one_fluid_as_two_phase(c), one_fluid_as_two_phase(v));
  const bool dbl = c.precision == lbm::Precision::float64;
  if (c.two_phase->phase_lattice == "D3Q27") return make_two_phase_d3q27_d3q27_double(c, v);  // checked by read_case
  if (c.lattice == lbm::LatticeKind::d3q19)
    return dbl ? make_two_phase_d3q15_d3q19_double(c, v) : make_two_phase_d3q15_d3q19_float(c, v);
  return dbl ? make_two_phase_d3q15_d3q27_double(c, v) : make_two_phase_d3q15_d3q27_float(c, v);
}

}  // namespace leap::drivers
