#include "case_spec.hpp"

#include <cmath>
#include <fmt/format.h>

#include "body/mesh.hpp"
#include "swimmer_case.hpp"
#include "toml_reader.hpp"

namespace leap::drivers {

namespace {

constexpr double kHuge = 1e30;

int axis_index(Section& s, const std::string& key, const std::string& v) {
  if (v == "x") return 0;
  if (v == "y") return 1;
  if (v == "z") return 2;
  s.fail(key, "expected \"x\", \"y\" or \"z\"");
}

FaceSpec read_face(Section& b, const std::string& key) {
  static const std::vector<std::string> types{"periodic", "no_slip", "free_slip", "moving_wall", "velocity", "outflow"};
  auto to_type = [](const std::string& t) {
    if (t == "periodic") return lbm::FaceType::periodic;
    if (t == "no_slip") return lbm::FaceType::no_slip;
    if (t == "free_slip") return lbm::FaceType::free_slip;
    if (t == "outflow") return lbm::FaceType::outflow;
    return lbm::FaceType::moving_wall;  // moving_wall, velocity: bounce-back with the face velocity
  };
  FaceSpec f;
  const toml::node* n = b.node(key);
  if (!n) b.fail(key, "missing boundary condition (one of periodic, no_slip, free_slip, moving_wall, velocity, outflow)");
  if (n->is_string()) {
    f.type = to_type(b.choice(key, types, ""));
    if (f.type == lbm::FaceType::moving_wall)
      b.fail(key, "a moving_wall or velocity face needs a velocity: { type = \"moving_wall\", velocity = [u, v, w] }");
    return f;
  }
  Section t = b.table(key);
  const std::string type = t.choice("type", types, "");
  if (type.empty()) t.fail("type", "missing required key (periodic, no_slip, free_slip, moving_wall, velocity or outflow)");
  f.type = to_type(type);
  f.inflow_outflow = type == "velocity";
  if (f.type == lbm::FaceType::moving_wall) {
    auto v = t.vec3("velocity", "m/s");
    if (!v) t.fail("velocity", "missing required key for a " + type + " face (m/s)");
    f.velocity = *v;
  }
  if (f.inflow_outflow) f.phase = t.number("phase", 1.0, 0.0, 1.0);  // what flows in: 1 water, 0 air
  else if (t.has("phase")) t.fail("phase", "only a velocity face carries a phase");
  if (t.has("contact_angle")) {
    if ((f.type != lbm::FaceType::no_slip && f.type != lbm::FaceType::moving_wall) || f.inflow_outflow)
      t.fail("contact_angle", "a contact angle belongs to a wall (no_slip or moving_wall)");
    // 5..175 degrees: closer to 0 or 180 the wall is completely wetted or dry and no contact line
    // forms on a W-wide interface.
    f.contact_angle = t.number("contact_angle", 90.0, 5.0, 175.0, false, "degrees");
  }
  t.check_unused();
  return f;
}

// A fluid table { density = ..., dynamic_viscosity = ... | kinematic_viscosity = ... }.
void read_fluid(Section& parent, const std::string& key, double& density, double& nu) {
  if (!parent.has(key)) parent.fail(key, "missing fluid: { density = kg/m^3, dynamic_viscosity = Pa s }");
  Section f = parent.table(key);
  density = f.required_number("density", 0, kHuge, true, "kg/m^3");
  auto kn = f.number("kinematic_viscosity", 0, kHuge, true, "m^2/s");
  auto dn = f.number("dynamic_viscosity", 0, kHuge, true, "Pa s");
  if (bool(kn) == bool(dn)) f.fail("dynamic_viscosity", "give exactly one of dynamic_viscosity (Pa s) or kinematic_viscosity (m^2/s)");
  nu = kn ? *kn : *dn / density;
  f.check_unused();
}

std::array<double, 3> unit(Section& s, const std::string& key, std::array<double, 3> v) {
  const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (!(n > 0)) s.fail(key, "must not be zero");
  for (double& x : v) x /= n;
  return v;
}

ShapeSpec read_shape(Section& s) {
  ShapeSpec sh;
  const std::string type = s.choice("type", {"half_space", "sphere", "box", "cylinder"}, "");
  if (type.empty()) s.fail("type", "missing: half_space, sphere, box or cylinder");
  sh.subtract = s.choice("operation", {"union", "difference"}, "union") == "difference";
  auto need3 = [&](const std::string& k) {
    auto v = s.vec3(k, "m");
    if (!v) s.fail(k, "missing required key for a " + type);
    return *v;
  };
  if (type == "half_space") {
    sh.type = ShapeSpec::Type::half_space;
    sh.point = need3("point");
    sh.vector = unit(s, "normal", need3("normal"));
    sh.amplitude = s.number("amplitude", 0.0, 0, kHuge, false, "m");
    sh.wavelength = s.number("wavelength", 1.0, 0, kHuge, true, "m");
    sh.along = axis_index(s, "along", s.string("along").value_or("x"));
  } else if (type == "sphere") {
    sh.type = ShapeSpec::Type::sphere;
    sh.point = need3("center");
    sh.radius = s.required_number("radius", 0, kHuge, true, "m");
  } else if (type == "box") {
    sh.type = ShapeSpec::Type::box;
    sh.point = need3("min");
    sh.vector = need3("max");
    for (int a = 0; a < 3; ++a)
      if (!(sh.vector[a] > sh.point[a])) s.fail("max", "each component must exceed min");
  } else {
    sh.type = ShapeSpec::Type::cylinder;
    sh.point = need3("center");
    sh.vector = unit(s, "axis", need3("axis"));
    sh.radius = s.required_number("radius", 0, kHuge, true, "m");
  }
  s.check_unused();
  return sh;
}

// [body] shape and its keys: the Shape (a mesh read and checked) and its rigid kinematics.
void read_body_shape(Section& s, const CaseSpec& c, BodySpec& b) {
  b.shape_name = s.choice("shape", {"sphere", "ellipsoid", "box", "cylinder", "mesh", "dolphin", "eel"}, "");
  if (b.shape_name.empty()) s.fail("shape", "missing: sphere, ellipsoid, box, cylinder, mesh, dolphin or eel");
  auto need3 = [&](const std::string& k, const char* unit) {
    auto v = s.vec3(k, unit);
    if (!v) s.fail(k, "missing required key for a " + b.shape_name);
    for (double x : *v)
      if (!(x > 0)) s.fail(k, "each component must be positive");
    return body::Vec3((*v)[0], (*v)[1], (*v)[2]);
  };
  if (b.shape_name == "sphere") {
    b.shape = std::make_shared<body::Sphere>(s.required_number("radius", 0, kHuge, true, "m"));
  } else if (b.shape_name == "ellipsoid") {
    b.shape = std::make_shared<body::Ellipsoid>(need3("semi_axes", "m"));
  } else if (b.shape_name == "box") {
    b.shape = std::make_shared<body::Box>(0.5 * need3("size", "m"));
  } else if (b.shape_name == "cylinder") {
    b.shape = std::make_shared<body::Cylinder>(s.required_number("radius", 0, kHuge, true, "m"),
                                               0.5 * s.required_number("length", 0, kHuge, true, "m"));
  } else if (b.shape_name == "dolphin" || b.shape_name == "eel") {
    // Generated in the swimmer's frame (swimmer_case.hpp): the head at the origin, along +x.
    b.swimmer_length = s.required_number("length", 0, kHuge, true, "m");
    // The dolphin's surface grid: rings at most a third of a cell apart (3 L / dx, rounded up to ten),
    // between 100 (where it meets its shape targets, leap mesh dolphin) and the paper's 200.
    const long grid = std::clamp(long(std::ceil(0.3 * b.swimmer_length / c.dx - 1e-9)) * 10, 100L, 200L);
    long stations = grid, around = grid;
    if (b.shape_name == "dolphin") {
      stations = s.integer("surface_stations", 16, 10000).value_or(grid);
      around = s.integer("surface_around", 16, 10000).value_or(grid);
    }
    b.shape = std::make_shared<body::MeshShape>(generated_swimmer_shape(b.shape_name, b.swimmer_length, int(stations), int(around)),
                                                b.shape_name);
  } else {
    auto f = s.string("file");
    if (!f) s.fail("file", "missing required key for a mesh (a path relative to the case directory)");
    const double scale = s.number("scale", 1.0, 0, kHuge, true);
    const std::filesystem::path path = c.dir / *f;
    try {
      body::TriangleMesh m = body::load_mesh(path, scale);
      body::require_closed(m, path.string(), &b.mesh_note);
      b.shape = std::make_shared<body::MeshShape>(std::move(m), path.filename().string());
    } catch (const body::MeshError& e) {
      s.fail("file", e.what());
    }
  }
}

// [body] density, position and orientation.
void read_body_placement(Section& s, const CaseSpec& c, BodySpec& b) {
  b.density = s.required_number("density", 0, kHuge, true, "kg/m^3");
  auto pos = s.vec3("position", "m");
  if (!pos) s.fail("position", "missing required key: the centre of mass (m)");
  b.position = *pos;
  for (int a = 0; a < 3; ++a) {
    const double lo = c.origin[a], hi = c.origin[a] + c.cells[a] * c.dx;
    if (b.position[a] < lo || b.position[a] > hi)
      s.fail("position", fmt::format("the centre of mass must lie in the domain ({:g} to {:g} m on axis {})", lo, hi, a));
  }
  if (s.has("orientation")) {
    const toml::array* q = s.node("orientation")->as_array();
    if (!q || q->size() != 4) s.fail("orientation", "expected a unit quaternion [w, x, y, z] (body to world)");
    double n2 = 0;
    for (std::size_t k = 0; k < 4; ++k) {
      auto v = q->get(k)->value<double>();
      if (!v) s.fail("orientation", "expected numbers");
      b.orientation[k] = *v;
      n2 += *v * *v;
    }
    if (std::abs(std::sqrt(n2) - 1) > 1e-6) s.fail("orientation", fmt::format("the quaternion must have norm 1 (it has {:.9g})", std::sqrt(n2)));
  }
  // The paper's theta_z (sec. 3): for a body whose head points along its -x axis, swimming towards
  // -x in the x-y plane, the angle of the head above the horizontal; the orientation is the
  // rotation by -theta_z about z.
  if (s.has("theta_z")) {
    if (s.has("orientation")) s.fail("theta_z", "give either orientation or theta_z, not both");
    const double th = s.number("theta_z", 0.0, -180.0, 180.0, false, "degrees") * M_PI / 180.0;
    b.orientation = {std::cos(-th / 2), 0.0, 0.0, std::sin(-th / 2)};
  }
}

// [body] velocities, wetting, wall, and the degrees of freedom per world axis.
void read_body_motion(Section& s, BodySpec& b) {
  b.velocity = s.vec3("velocity", "m/s").value_or(b.velocity);
  b.angular_velocity = s.vec3("angular_velocity", "rad/s").value_or(b.angular_velocity);
  b.contact_angle = s.number("contact_angle", 90.0, 5.0, 175.0, false, "degrees");
  b.wall = s.choice("wall", {"no_slip", "free_slip"}, "no_slip");
  b.virtual_mass = s.number("virtual_mass", 0.0, 0.0, 100.0);
  b.forced_outside = s.number("forced_outside", s.has("swimming") ? 0.5 : 0.0, 0.0, 0.9, false, "cells");
  b.start_layer = s.number("start_layer", 0.0, 0.0, 4.0, false, "cells");
  b.inside = s.choice("inside", {"transported", "outside"}, "transported");
  const std::vector<std::string> dofs{"free", "fixed", "prescribed"};
  for (const char* key : {"translation", "rotation"}) {
    if (!s.has(key)) continue;
    auto v = s.strings(key, dofs);
    if (!v || v->size() != 3) s.fail(key, "expected three of \"free\", \"fixed\", \"prescribed\" (per world axis x, y, z)");
    auto& dst = std::string(key) == "translation" ? b.translation : b.rotation;
    for (int a = 0; a < 3; ++a) dst[a] = (*v)[a];
  }
  for (int a = 0; a < 3; ++a) {
    if (b.translation[a] == "fixed" && b.velocity[a] != 0)
      s.fail("velocity", fmt::format("axis {} is fixed: its velocity must be 0 (use \"prescribed\" for a constant speed)", a));
    if (b.rotation[a] == "fixed" && b.angular_velocity[a] != 0)
      s.fail("angular_velocity", fmt::format("rotation axis {} is fixed: its angular velocity must be 0", a));
  }
}

// [[body.events]]: root-function events on a coordinate of the centre of mass.
void read_body_events(Section& s, const CaseSpec& c, BodySpec& b) {
  if (s.has("events")) {
    const toml::array* arr = s.node("events")->as_array();
    if (!arr) s.fail("events", "expected an array of { name, axis, level, direction } tables");
    for (std::size_t k = 0; k < arr->size(); ++k) {
      const toml::table* t = arr->get(k)->as_table();
      if (!t) s.fail("events", "element " + std::to_string(k) + " is not a table");
      Section e(t, "body.events[" + std::to_string(k) + "]", c.file.string(), int(t->source().begin.line));
      BodyEventSpec ev;
      auto name = e.string("name");
      if (!name || name->empty()) e.fail("name", "missing required key (the event's name in events.csv)");
      ev.name = *name;
      ev.axis = axis_index(e, "axis", e.string("axis").value_or("y"));
      ev.level = e.required_number("level", -kHuge, kHuge, false, "m");
      const std::string d = e.choice("direction", {"up", "down", "either"}, "either");
      ev.direction = d == "up" ? 1 : d == "down" ? -1 : 0;
      ev.set_velocity = e.vec3("set_velocity", "m/s");
      ev.set_angular_velocity = e.vec3("set_angular_velocity", "rad/s");
      for (int a = 0; a < 3; ++a) {
        if (ev.set_velocity && (*ev.set_velocity)[a] != 0 && b.translation[a] != "prescribed")
          e.fail("set_velocity", fmt::format("axis {} is not prescribed: an event sets the velocity of prescribed axes only", a));
        if (ev.set_angular_velocity && (*ev.set_angular_velocity)[a] != 0 && b.rotation[a] != "prescribed")
          e.fail("set_angular_velocity",
                 fmt::format("rotation axis {} is not prescribed: an event sets the angular velocity of prescribed axes only", a));
      }
      e.check_unused();
      b.events.push_back(ev);
    }
  }
}

// [body.swimming] (swimmer_case.hpp), or a rigid body.
void read_body_kinematics(Section& s, const CaseSpec& c, BodySpec& b) {
  if (!s.has("swimming")) {
    b.kinematics = std::make_shared<body::RigidKinematics>(b.shape);
    return;
  }
  Section w = s.table("swimming");
  const auto* mesh = dynamic_cast<const body::MeshShape*>(b.shape.get());
  if (!mesh) s.fail("swimming", "a swimmer's shape is a mesh, dolphin or eel");
  b.kinematics = read_swimming(w, c.file.string(), b, mesh->mesh(), b.swimmer_length, c.dx, b.shape);
  if (w.string("schedule").value_or("none") == "paper") b.jump_surface = w.number("surface", 0.0, -kHuge, kHuge, false, "m");
}

BodySpec read_body(Section& s, const CaseSpec& c) {
  BodySpec b;
  read_body_shape(s, c, b);
  read_body_placement(s, c, b);
  read_body_motion(s, b);
  read_body_events(s, c, b);
  read_body_kinematics(s, c, b);
  b.position_origin = s.origin("position");
  s.check_unused();
  return b;
}

// [domain]: the grid.
void read_domain(CaseReader& r, CaseSpec& c) {
  const std::string file = c.file.string();
  Section& d = r.section("domain");
  if (!d.present()) throw CaseError(case_message(file, 0, "[domain]", "missing required section"));
  c.dx = d.required_number("dx", 0, kHuge, true, "m");
  auto cells = d.ivec3("cells", 1, 100000);
  auto size = d.vec3("size", "m");
  if (cells && size) d.fail("size", "give either cells or size, not both");
  if (!cells && !size) d.fail("cells", "missing: give cells = [nx, ny, nz] or size = [Lx, Ly, Lz] (m)");
  if (cells) {
    for (int a = 0; a < 3; ++a) c.cells[a] = int((*cells)[a]);
  } else {
    for (int a = 0; a < 3; ++a) {
      const double n = (*size)[a] / c.dx;
      if (!((*size)[a] > 0) || std::abs(n - std::round(n)) > 1e-6 * std::max(1.0, n) || std::round(n) < 1)
        d.fail("size", fmt::format("each extent must be a positive whole multiple of dx ({:g} m / {:g} m = {:g})",
                                   (*size)[a], c.dx, n));
      if (std::round(n) > 100000)  // the range of cells = [...]
        d.fail("size", fmt::format("{:g} m / {:g} m = {:g} cells along an axis: at most 100000", (*size)[a], c.dx, n));
      c.cells[a] = int(std::round(n));
    }
  }
  c.origin = d.vec3("origin", "m").value_or(std::array<double, 3>{0, 0, 0});
  c.grid_origin = d.origin(cells ? "cells" : "dx");
}

// [fluid] (one fluid) or [fluids] with [interface] and [les] (water and air).
void read_fluids(CaseReader& r, CaseSpec& c) {
  const std::string file = c.file.string();
  Section& fl = r.section("fluid");
  Section& fls = r.section("fluids");
  if (fl.present() && fls.present())
    throw CaseError(case_message(file, fls.line(), "[fluids]", "give [fluid] (one fluid) or [fluids] (water and air), not both"));
  if (fls.present()) {
    TwoPhaseSpec tp;
    read_fluid(fls, "water", tp.heavy_density, tp.heavy_viscosity);
    read_fluid(fls, "air", tp.light_density, tp.light_viscosity);
    if (!(tp.light_density <= tp.heavy_density)) fls.fail("air", "the air density must not exceed the water density");
    tp.surface_tension = fls.required_number("surface_tension", 0, kHuge, false, "N/m");
    tp.viscosity_interpolation = fls.choice("viscosity_interpolation", {"harmonic_mu", "linear_mu", "linear_nu"}, "harmonic_mu");
    Section& itf = r.section("interface");
    tp.width = itf.number("width", 4.0, 2.0, 10.0);
    tp.mobility = itf.number("mobility", 0.05, 0, 1, true);
    tp.phase_lattice = itf.choice("lattice", {"D3Q15", "D3Q27"}, "D3Q15");
    Section& les = r.section("les");
    tp.les_model = les.choice("model", {"none", "vreman", "smagorinsky"}, "none");
    // Vreman (2004): c = 2.5 C_s^2, about 0.07 for C_s = 0.17; Smagorinsky C_s = 0.17 (DESIGN 3).
    tp.les_constant = les.number("constant", tp.les_model == "smagorinsky" ? 0.17 : 0.07, 0, 1, true);
    if (les.has("constant") && tp.les_model == "none") les.fail("constant", "set [les] model = \"vreman\" or \"smagorinsky\" to use a constant");
    c.two_phase = tp;
    c.density = tp.heavy_density;
    c.kinematic_viscosity = tp.heavy_viscosity;
  } else {
    Section& les = r.section("les");
    if (les.present()) throw CaseError(case_message(file, les.line(), "[les]", "LES is implemented for two-phase cases ([fluids]) only"));
    c.density = fl.number("density", 1000.0, 0, kHuge, true, "kg/m^3");
    auto nu = fl.number("kinematic_viscosity", 0, kHuge, true, "m^2/s");
    auto mu = fl.number("dynamic_viscosity", 0, kHuge, true, "Pa s");
    if (nu && mu) fl.fail("dynamic_viscosity", "give either kinematic_viscosity or dynamic_viscosity, not both");
    if (!nu && !mu) fl.fail("kinematic_viscosity", "missing: give kinematic_viscosity (m^2/s) or dynamic_viscosity (Pa s)");
    c.kinematic_viscosity = nu ? *nu : *mu / c.density;
  }
}

// [time]: the end time, the peak speed and the one key that fixes dt.
void read_time(CaseReader& r, CaseSpec& c) {
  const std::string file = c.file.string();
  Section& t = r.section("time");
  if (!t.present()) throw CaseError(case_message(file, 0, "[time]", "missing required section"));
  c.end_time = t.required_number("end_time", 0, kHuge, true, "s");
  c.peak_speed = t.required_number("peak_speed", 0, kHuge, true, "m/s");
  auto dt = t.number("dt", 0, kHuge, true, "s");
  auto tau = t.number("tau", 0.5, kHuge, true);
  auto ulat = t.number("lattice_velocity", 0, 0.5, true);
  const int given = int(bool(dt)) + int(bool(tau)) + int(bool(ulat));
  if (given != 1)
    t.fail(given == 0 ? "end_time" : ulat ? "lattice_velocity" : "tau",
           "give exactly one of dt (s), tau, or lattice_velocity (for the peak speed)");
  c.time_key = dt ? "dt" : tau ? "tau" : "lattice_velocity";
  c.time_origin = t.origin(c.time_key);
  if (dt) { c.dt_rule = TimeStepRule::dt; c.dt_value = *dt; }
  if (tau) { c.dt_rule = TimeStepRule::tau; c.dt_value = *tau; }
  if (ulat) { c.dt_rule = TimeStepRule::lattice_velocity; c.dt_value = *ulat; }
}

// [lattice]: velocity set, collision operator, precision.
void read_lattice(CaseReader& r, CaseSpec& c) {
  Section& l = r.section("lattice");
  const std::string vs = l.choice("velocity_set", {"D3Q19", "D3Q27"}, "D3Q19");
  c.lattice = vs == "D3Q19" ? lbm::LatticeKind::d3q19 : lbm::LatticeKind::d3q27;
  const std::string col = l.choice("collision", {"bgk", "trt", "central_moment"}, "central_moment");
  c.collision = col == "bgk" ? lbm::CollisionKind::bgk
                : col == "trt" ? lbm::CollisionKind::trt : lbm::CollisionKind::central_moment;
  const std::string pr = l.choice("precision", {"double", "float"}, "double");
  c.precision = pr == "double" ? lbm::Precision::float64 : lbm::Precision::float32;
  c.trt_magic = l.number("trt_magic", 3.0 / 16.0, 0, kHuge, true);
  c.bulk_rate = l.number("bulk_rate", 1.0, 0, 2, true);
  if (c.two_phase && c.collision != lbm::CollisionKind::central_moment)
    l.fail("collision", "two-phase flow runs with the central-moment operator only");
  if (c.two_phase && c.two_phase->phase_lattice == "D3Q27" &&
      (c.lattice != lbm::LatticeKind::d3q27 || c.precision != lbm::Precision::float64))
    r.section("interface").fail("lattice", "the D3Q27 phase field is built for velocity_set = \"D3Q27\" with precision = \"double\"");
}

// [forcing] and [boundary] (the six faces).
void read_forcing_and_boundary(CaseReader& r, CaseSpec& c) {
  const std::string file = c.file.string();
  Section& f = r.section("forcing");
  c.acceleration = f.vec3("acceleration", "m/s^2").value_or(std::array<double, 3>{0, 0, 0});
  c.pressure_gradient = f.vec3("pressure_gradient", "Pa/m").value_or(std::array<double, 3>{0, 0, 0});

  Section& b = r.section("boundary");
  if (!b.present()) throw CaseError(case_message(file, 0, "[boundary]", "missing required section (x_min ... z_max)"));
  for (int k = 0; k < 6; ++k) {
    c.faces[k] = read_face(b, lbm::face_name(k));
    if (c.faces[k].velocity[k / 2] != 0 && !c.faces[k].inflow_outflow)
      b.fail(lbm::face_name(k), "a moving_wall slides in its own plane: the velocity component normal to the face must be 0 "
                                "(an inflow or outflow is a \"velocity\" face)");
    if (c.faces[k].inflow_outflow) {
      for (int a = 0; a < 3; ++a)
        if (a != k / 2 && c.faces[k].velocity[a] != 0)
          b.fail(lbm::face_name(k), "a velocity face (inflow or outflow) takes a velocity normal to the face only");
    }
    if (c.faces[k].contact_angle != 90 && !c.two_phase)
      b.fail(lbm::face_name(k), "contact_angle needs a two-phase case ([fluids])");
  }
  for (int a = 0; a < 3; ++a) {
    const bool p0 = c.faces[2 * a].type == lbm::FaceType::periodic;
    const bool p1 = c.faces[2 * a + 1].type == lbm::FaceType::periodic;
    if (p0 != p1) b.fail(lbm::face_name(2 * a + (p0 ? 1 : 0)), "periodic faces come in pairs: both or neither of " +
                                                                std::string(lbm::face_name(2 * a)) + " and " + lbm::face_name(2 * a + 1));
  }
}

// [initial]: the initial velocity, the water region (two-phase), a shear wave.
void read_initial(CaseReader& r, CaseSpec& c) {
  const std::string file = c.file.string();
  Section& in = r.section("initial");
  c.initial_velocity = in.vec3("velocity", "m/s").value_or(std::array<double, 3>{0, 0, 0});
  if (c.two_phase) {
    Section water = in.table("water");
    if (!water.present()) in.fail("water", "a two-phase case needs [initial.water] with shapes = [...]");
    const toml::node* shapes = water.node("shapes");
    const toml::array* arr = shapes ? shapes->as_array() : nullptr;
    if (!arr || arr->empty()) water.fail("shapes", "expected a non-empty array of shape tables");
    for (std::size_t k = 0; k < arr->size(); ++k) {
      const toml::table* t = arr->get(k)->as_table();
      if (!t) water.fail("shapes", "element " + std::to_string(k) + " is not a table");
      Section s(t, "initial.water.shapes[" + std::to_string(k) + "]", file, int(t->source().begin.line));
      c.two_phase->shapes.push_back(read_shape(s));
    }
    c.two_phase->capillary_start = in.choice("pressure", {"balanced", "hydrostatic"}, "balanced") == "balanced";
    c.two_phase->velocity_heavy = water.vec3("velocity", "m/s").value_or(c.initial_velocity);
    water.check_unused();
    Section air = in.table("air");
    c.two_phase->velocity_light = air.vec3("velocity", "m/s").value_or(c.initial_velocity);
    air.check_unused();
  }
  if (in.has("shear_wave")) {
    Section sw = in.table("shear_wave");
    ShearWaveSpec s;
    s.amplitude = sw.required_number("amplitude", 0, kHuge, true, "m/s");
    s.velocity_axis = axis_index(sw, "velocity_axis", sw.string("velocity_axis").value_or("x"));
    s.wave_axis = axis_index(sw, "wave_axis", sw.string("wave_axis").value_or("y"));
    if (s.wave_axis == s.velocity_axis) sw.fail("wave_axis", "must differ from velocity_axis (a shear wave is transverse)");
    s.modes = int(sw.integer("modes", 1, 1000).value_or(1));
    sw.check_unused();
    c.shear_wave = s;
  }
}

// [output]: directory, schedules and fields.
void read_output(CaseReader& r, CaseSpec& c) {
  Section& o = r.section("output");
  c.output_dir = c.dir / o.string("directory").value_or("output");
  c.fields_every = o.number("fields_every", 0.0, 0, kHuge, false, "s");
  c.series_every = o.number("series_every", 0.0, 0, kHuge, false, "s");
  c.checkpoint_every = o.number("checkpoint_every", 0.0, 0, kHuge, false, "s");
  c.checkpoint_wall = o.number("checkpoint_wall", 0.0, 0, kHuge, false, "s");
  c.checkpoint_keep = int(o.integer("checkpoint_keep", 1, 1000).value_or(2));
  if (c.two_phase) c.fields.push_back("phase");
  if (auto fl2 = o.strings("fields", {"density", "velocity", "pressure", "phase"})) {
    for (const auto& f2 : *fl2)
      if (f2 == "phase" && !c.two_phase) o.fail("fields", "\"phase\" exists only in two-phase cases ([fluids])");
    for (std::size_t i = 0; i < fl2->size(); ++i)
      for (std::size_t j = 0; j < i; ++j)
        if ((*fl2)[i] == (*fl2)[j]) o.fail("fields", "\"" + (*fl2)[i] + "\" is listed twice");
    c.fields = *fl2;
  }
}

}  // namespace

CaseSpec read_case(const std::filesystem::path& case_dir, const std::vector<std::string>& overrides, const std::string& preset) {
  CaseSpec c;
  c.dir = case_dir;
  c.file = case_dir / "case.toml";
  if (!std::filesystem::is_directory(case_dir))
    throw CaseError(case_dir.string() + ": not a case directory (it does not exist)");
  if (!std::filesystem::exists(c.file))
    throw CaseError(c.file.string() + ": missing file (a case directory holds case.toml)");
  CaseReader r(c.file.string(), overrides, preset);

  Section& cs = r.section("case");
  c.name = cs.string("name").value_or(std::filesystem::absolute(case_dir).lexically_normal().filename().string());
  if (c.name.empty()) c.name = "case";
  c.description = cs.string("description").value_or("");
  read_domain(r, c);
  read_fluids(r, c);
  read_time(r, c);
  read_lattice(r, c);
  read_forcing_and_boundary(r, c);
  read_initial(r, c);
  read_output(r, c);
  Section& bd = r.section("body");
  if (bd.present()) {
    // A body runs with the two-phase kernel (model.hpp, runs_two_phase_kernel), which has only the
    // central-moment operator.
    if (!c.two_phase && c.collision != lbm::CollisionKind::central_moment)
      r.section("lattice").fail("collision", "a case with a [body] runs with the central-moment operator only");
    c.body = read_body(bd, c);
  }

  Section& g = r.section("guard");
  c.max_lattice_velocity = g.number("max_lattice_velocity", 0.35, 0, 0.57735, true);
  r.check_unused();
  return c;
}

void check_body_start(const CaseSpec& c) {
  if (!c.body) return;
  const BodySpec& b = *c.body;
  // The shape as read: a swimmer's reference (undeformed) surface, which it starts from when its
  // schedule starts at p = 0 (the paper's). The kinematics is not asked (Swimmer::set_time would
  // start its clock here, before the body's own start).
  const body::Shape& shape = *b.shape;
  const body::Vec3 c0 = shape.mass_properties().centroid;
  const Eigen::Quaterniond q =
      Eigen::Quaterniond(b.orientation[0], b.orientation[1], b.orientation[2], b.orientation[3]).normalized();
  const body::Vec3 x(b.position[0], b.position[1], b.position[2]);
  const auto support = [&](const body::Vec3& d) {  // as ImmersedBody::world_support
    const body::Vec3 db = q.conjugate() * d;
    return d.dot(x) + shape.support(db) - db.dot(c0);
  };
  static const char* axis = "xyz";
  for (int a = 0; a < 3; ++a) {
    if (c.faces[2 * a].type != lbm::FaceType::periodic) continue;
    const body::Vec3 e = body::Vec3::Unit(a);
    const double lo = -support(-e), hi = support(e), end = c.origin[a] + c.cells[a] * c.dx;
    if (lo < c.origin[a] || hi > end)
      throw CaseError(fmt::format("{}: [body] position: the body reaches across the periodic faces of {} at the start ({} from {:.4g} "
                                  "to {:.4g} m, the box {:.4g} to {:.4g} m): a body is not mapped across a periodic face; move it, "
                                  "or make the box longer in {}",
                                  b.position_origin, axis[a], axis[a], lo, hi, c.origin[a], end, axis[a]));
  }
}

}  // namespace leap::drivers
