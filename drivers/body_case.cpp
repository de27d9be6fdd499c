#include "body_case.hpp"

#include <cmath>

#include <fmt/format.h>

#include "output.hpp"

namespace leap::drivers {

namespace {
body::Vec3 vec(const std::array<double, 3>& a) { return body::Vec3(a[0], a[1], a[2]); }
}  // namespace

std::unique_ptr<body::ImmersedBody> make_body(const CaseSpec& c) {
  const BodySpec& b = *c.body;
  body::RigidBodyState s;
  s.x = vec(b.position);
  s.q = Eigen::Quaterniond(b.orientation[0], b.orientation[1], b.orientation[2], b.orientation[3]).normalized();
  const body::MassProperties mp = b.kinematics->mass_properties();
  const double m = b.density * mp.volume;
  const Eigen::Matrix3d R = s.q.toRotationMatrix();
  s.P = m * vec(b.velocity);
  s.L = R * (b.density * mp.inertia) * R.transpose() * vec(b.angular_velocity);
  auto body = std::make_unique<body::ImmersedBody>(b.kinematics, b.density, Units::degrees_to_radians(b.contact_angle), s, 0.0,
                                                   vec(c.acceleration));
  auto dof = [](const std::string& d) {
    return d == "fixed" ? body::Dof::fixed : d == "prescribed" ? body::Dof::prescribed : body::Dof::free;
  };
  for (int a = 0; a < 3; ++a) {
    const double vel = b.velocity[a], om = b.angular_velocity[a];
    body->dynamics().set_translation(a, dof(b.translation[a]), [vel](double) { return vel; });
    body->dynamics().set_rotation(a, dof(b.rotation[a]), [om](double) { return om; });
  }
  for (const BodyEventSpec& e : b.events) {
    body->dynamics().add_event({e.name, e.axis, e.level, e.direction});
    if (!e.set_velocity && !e.set_angular_velocity) continue;
    const auto v = e.set_velocity, w = e.set_angular_velocity;
    const auto& trans = b.translation;
    const auto& rot = b.rotation;
    body->dynamics().on_event(e.name, [v, w, trans, rot](const body::EventHit&, body::RigidBody& d) {
      for (int a = 0; a < 3; ++a) {
        if (v && trans[a] == "prescribed") {
          const double va = (*v)[a];
          d.set_translation(a, body::Dof::prescribed, [va](double) { return va; });
        }
        if (w && rot[a] == "prescribed") {
          const double wa = (*w)[a];
          d.set_rotation(a, body::Dof::prescribed, [wa](double) { return wa; });
        }
      }
    });
  }
  body->constrain();
  return body;
}

body::Grid body_grid(const CaseSpec& c, const Units& u) {
  body::Grid g;
  g.block = {c.cells[0], c.cells[1], c.cells[2]};
  g.origin = vec(c.origin);
  g.units = u;
  return g;
}

body::CouplingOptions coupling_options(const CaseSpec& c, const Units& u) {
  const BodySpec& b = *c.body;
  body::CouplingOptions o;
  o.free_slip = b.wall == "free_slip";
  o.virtual_mass = b.virtual_mass;
  o.forced_outside = b.forced_outside;
  const bool one_fluid = !c.two_phase || c.two_phase->one_fluid;
  const bool outside = !one_fluid && b.inside == "outside";
  o.content_free = outside;
  o.sets_pressure = one_fluid || (outside && !o.free_slip);  // lbm/solid.hpp
  o.harmonic_pressure = outside;
  for (int a = 0; a < 3; ++a) o.gravity_lattice[std::size_t(a)] = u.acceleration_to_lattice(c.acceleration[a]);
  // A body whose centre lies on a free-slip face is one half of a symmetric body (coupling.hpp).
  for (int a = 0; a < 3; ++a)
    for (int side = 0; side < 2; ++side) {
      const double plane = c.origin[a] + side * c.cells[a] * c.dx;
      if (c.faces[2 * a + side].type == lbm::FaceType::free_slip && std::abs(b.position[a] - plane) < 1e-9 * c.dx)
        o.mirror[std::size_t(a)] = true;
    }
  return o;
}

void body_initial_velocity(const CaseSpec& c, const Units& u, const body::ImmersedBody& b, std::vector<double>& ux,
                           std::vector<double>& uy, std::vector<double>& uz) {
  const BodySpec& spec = *c.body;
  const body::RigidBody& d = b.dynamics();
  body::RigidMotion rigid;
  for (int a = 0; a < 3; ++a) {
    rigid.velocity[a] = d.imposed_velocity(a).value_or(spec.velocity[a]);
    rigid.angular_velocity[a] = d.imposed_angular_velocity(a).value_or(spec.angular_velocity[a]);
  }
  rigid.centre = d.state().x;
  const bool deforms = b.kinematics().deforms();
  const body::Placement pl = b.placement();
  const body::Grid g = body_grid(c, u);
  // The material velocity of ImmersedBody::velocity_at, with the rigid part from the imposed or the
  // initial velocities (the dynamics' own velocity() is P / m, which need not round back to them).
  for (int z = 0; z < c.cells[2]; ++z)
    for (int y = 0; y < c.cells[1]; ++y)
      for (int x = 0; x < c.cells[0]; ++x) {
        const body::Vec3 p = g.cell_centre(x, y, z);
        const double psi = b.signed_distance(p);
        const double B = spec.start_layer > 0 ? std::max(body::solid_fraction(psi, c.dx), std::clamp(1.0 - psi / (c.dx * spec.start_layer), 0.0, 1.0))
                                              : body::solid_fraction(psi, c.dx);
        if (B <= 0) continue;
        const body::Vec3 us = deforms ? body::Vec3(rigid.at(p) + pl.q * b.kinematics().deformation_velocity(pl.to_body(p)))
                                      : rigid.at(p);
        const std::size_t k = g.block.interior_index(x, y, z);
        ux[k] = (1 - B) * ux[k] + B * u.velocity_to_lattice(us[0]);
        uy[k] = (1 - B) * uy[k] + B * u.velocity_to_lattice(us[1]);
        uz[k] = (1 - B) * uz[k] + B * u.velocity_to_lattice(us[2]);
      }
}

void BodyOutput::open(const std::filesystem::path& dir, std::optional<long> after) {
  if (after) {
    truncate_rows_after(dir / "body.csv", *after);
    series_.open(dir / "body.csv", std::ios::app);
  } else {
    series_.open(dir / "body.csv");
    series_ << "step,time_s,x_m,y_m,z_m,qw,qx,qy,qz,roll_deg,pitch_deg,yaw_deg,vx_m_s,vy_m_s,vz_m_s,wx_rad_s,wy_rad_s,"
               "wz_rad_s,fx_N,fy_N,fz_N,tx_N_m,ty_N_m,tz_N_m,low_m,high_m";
    for (const auto& [name, value] : kinematics_->series(body::Placement{})) series_ << "," << name;
    series_ << "\n";
  }
  if (!series_) throw std::runtime_error("cannot write " + (dir / "body.csv").string());
  events_file_.open(dir / "events.csv");
  events_file_ << "event,time_s,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s\n";
  for (const auto& h : events_) write_event(h, mass_);
  events_file_.flush();
  if (!events_file_) throw std::runtime_error("cannot write " + (dir / "events.csv").string());
}

void BodyOutput::write_event(const body::EventHit& h, double mass) {
  if (!events_file_) return;
  events_file_ << fmt::format("{},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g}\n", h.name, h.time, h.state.x[0], h.state.x[1],
                              h.state.x[2], h.state.P[0] / mass, h.state.P[1] / mass, h.state.P[2] / mass);
  events_file_.flush();
}

void BodyOutput::record(const body::Loads& loads, const std::vector<body::EventHit>& hits, double mass) {
  last_ = loads;
  force_sum_ += loads.force;
  torque_sum_ += loads.torque;
  ++load_steps_;
  mass_ = mass;
  for (const auto& h : hits) {
    events_.push_back(h);
    write_event(h, mass);
  }
}

void BodyOutput::state(lbm::StateArchive& a) {
  if (jump_) jump_->state(a);
  a.array("load_force", last_.force.data(), 3);
  a.array("load_torque", last_.torque.data(), 3);
  a.array("load_force_sum", force_sum_.data(), 3);
  a.array("load_torque_sum", torque_sum_.data(), 3);
  a.value("load_steps", load_steps_);
  a.value("event_mass", mass_);
  a.array("system_momentum_first", momentum_first_.data(), 3);
  a.array("system_momentum_last", momentum_last_.data(), 3);
  a.flag("system_momentum_known", have_momentum_);
  // The events: names as character codes separated by newlines, times, and 13 state values each.
  std::vector<double> names, times, states;
  for (const auto& h : events_) {
    names.insert(names.end(), h.name.begin(), h.name.end());
    names.push_back('\n');
    times.push_back(h.time);
    const auto& s = h.state;
    for (double v : {s.x[0], s.x[1], s.x[2], s.q.w(), s.q.x(), s.q.y(), s.q.z(), s.P[0], s.P[1], s.P[2], s.L[0], s.L[1], s.L[2]})
      states.push_back(v);
  }
  a.vector("event_names", names);
  a.vector("event_times", times);
  a.vector("event_states", states);
  if (!a.restoring()) return;
  events_.clear();
  std::string name;
  std::size_t k = 0;
  for (double c : names) {
    if (c != '\n') {
      name += char(c);
      continue;
    }
    if (k >= times.size() || 13 * (k + 1) > states.size()) throw std::runtime_error("checkpoint: inconsistent event history");
    body::EventHit h{name, times[k], {}};
    const double* v = states.data() + 13 * k;
    h.state.x = body::Vec3(v[0], v[1], v[2]);
    h.state.q = Eigen::Quaterniond(v[3], v[4], v[5], v[6]);
    h.state.P = body::Vec3(v[7], v[8], v[9]);
    h.state.L = body::Vec3(v[10], v[11], v[12]);
    events_.push_back(h);
    name.clear();
    ++k;
  }
}

std::array<double, 3> tait_bryan_degrees(const Eigen::Quaterniond& q) {
  const Eigen::Matrix3d R = q.normalized().toRotationMatrix();
  const double deg = 180.0 / M_PI;
  // + 0.0: no negative zero in the output; atan2's -180 is +180 of the half-open range.
  auto half_open = [](double a) { return a <= -180.0 ? a + 360.0 : a + 0.0; };
  const double roll = std::atan2(R(2, 1), R(2, 2)) * deg;
  const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0)) * deg + 0.0;
  const double yaw = std::atan2(R(1, 0), R(0, 0)) * deg;
  return {half_open(roll), pitch, half_open(yaw)};
}

void BodyOutput::write_series(long step, double t, const body::Coupling& coupling) {
  if (!series_) return;
  const auto& d = coupling.body().dynamics();
  const auto& s = d.state();
  const body::Vec3 v = d.velocity(), w = d.angular_velocity();
  const std::array<double, 3> e = tait_bryan_degrees(s.q);
  // The load of each row: its mean over the steps since the last row (none before the first step).
  const body::Vec3 F = load_steps_ ? body::Vec3(force_sum_ / double(load_steps_)) : last_.force;
  const body::Vec3 T = load_steps_ ? body::Vec3(torque_sum_ / double(load_steps_)) : last_.torque;
  force_sum_.setZero();
  torque_sum_.setZero();
  load_steps_ = 0;
  series_ << fmt::format("{},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.6g},{:.6g},{:.6g},{:.9g},{:.9g},{:.9g},"
                         "{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g}",
                         step, t, s.x[0], s.x[1], s.x[2], s.q.w(), s.q.x(), s.q.y(), s.q.z(), e[0], e[1], e[2], v[0], v[1],
                         v[2], w[0], w[1], w[2], F[0], F[1], F[2], T[0], T[1], T[2],
                         -coupling.body().world_support(-coupling.up()), coupling.body().world_support(coupling.up()));
  std::string extra;
  for (const auto& [name, value] : coupling.body().kinematics().series(coupling.body().placement())) extra += fmt::format(",{:.9g}", value);
  series_ << extra << "\n";
  series_.flush();
}

std::string BodyOutput::summary(const body::Coupling& coupling) const {
  const auto& b = coupling.body();
  const auto& d = b.dynamics();
  const auto& s = d.state();
  const body::Vec3 v = d.velocity();
  JsonObject j;
  j.add("shape", b.describe())
      .add("mass_kg", d.mass())
      .add("volume_m3", b.volume())
      .add("position_m", std::array<double, 3>{s.x[0], s.x[1], s.x[2]})
      .add("velocity_m_s", std::array<double, 3>{v[0], v[1], v[2]})
      .add("hydrodynamic_force_N", std::array<double, 3>{last_.force[0], last_.force[1], last_.force[2]})
      .add("covered_cells", long(coupling.field().cells.size()))
      .add("symmetry_factor", coupling.mirror_factor())
      .add("events", long(events_.size()));
  if (length_ > 0) j.add("length_m", length_);
  if (have_momentum_)
    j.add("system_momentum_first_kg_m_s", std::array<double, 3>{momentum_first_[0], momentum_first_[1], momentum_first_[2]})
        .add("system_momentum_last_kg_m_s", std::array<double, 3>{momentum_last_[0], momentum_last_[1], momentum_last_[2]});
  return j.str(2);
}

void BodyOutput::system_momentum(const body::Vec3& P) {
  if (!have_momentum_) momentum_first_ = P;
  momentum_last_ = P;
  have_momentum_ = true;
}

const body::EventHit* BodyOutput::first_event() const {
  for (const auto& e : events_)
    if (e.name == first_event_.name) return &e;
  return nullptr;
}

std::string body_outside_domain(const body::ImmersedBody& b, const body::Grid& g, const std::array<bool, 3>& periodic) {
  const body::Vec3 x = b.dynamics().state().x;
  const int n[3] = {g.block.nx, g.block.ny, g.block.nz};
  for (int a = 0; a < 3; ++a)
    if (!std::isfinite(x[a]) || x[a] < g.origin[a] || x[a] > g.origin[a] + n[a] * g.units.dx)
      return fmt::format("the body's centre of mass left the domain at ({:.4g}, {:.4g}, {:.4g}) m", x[0], x[1], x[2]);
  static const char* axis = "xyz";
  for (int a = 0; a < 3; ++a) {
    if (!periodic[std::size_t(a)]) continue;
    const body::Vec3 e = body::Vec3::Unit(a);
    const double lo = -b.world_support(-e), hi = b.world_support(e), end = g.origin[a] + n[a] * g.units.dx;
    if (lo < g.origin[a] || hi > end)
      return fmt::format("the body reached the periodic face {}_{} ({} from {:.4g} to {:.4g} m, the box {:.4g} to {:.4g} m): "
                         "a body is not mapped across a periodic face; make the box longer in {} or end the run earlier",
                         axis[a], lo < g.origin[a] ? "min" : "max", axis[a], lo, hi, g.origin[a], end, axis[a]);
  }
  return "";
}

}  // namespace leap::drivers
