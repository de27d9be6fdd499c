#include "swimmer_case.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "body/dolphin.hpp"
#include "body/eel.hpp"
#include "body/schedule.hpp"
#include "body/swimmer.hpp"

namespace leap::drivers {

namespace {
constexpr double kHuge = 1e30;
body::Vec3 vec(const std::array<double, 3>& a) { return body::Vec3(a[0], a[1], a[2]); }

// [body.swimming] law = "wave": constant (p, q), schedule = "paper" ((32)-(34)), or phases.
std::shared_ptr<body::SwimmingLaw> read_wave_schedule(Section& w, const std::string& file, const BodySpec& b, double length) {
  // The paper gives no wavelength; LEAP's default is the body length.
  const double wavelength = w.number("wavelength", length, 0, kHuge, true, "m");
  const std::string schedule = w.choice("schedule", {"none", "paper"}, "none");
  if (schedule == "paper") {
    if (w.has("phases")) w.fail("phases", "schedule = \"paper\" has its own phases; give one or the other");
    body::PaperSchedule ps;  // defaults: the paper's sec. 3.1
    ps.surface = w.required_number("surface", -kHuge, kHuge, false, "m");
    ps.ramp = w.number("ramp", ps.ramp, 0, kHuge, false, "s");
    ps.amplitude = w.number("amplitude", ps.amplitude, 0, kHuge, false, "m");
    ps.frequency = w.number("frequency", ps.frequency, 0, kHuge, true, "Hz");
    ps.curvature = w.number("curvature", ps.curvature, -kHuge, kHuge, false, "1/m");
    ps.after_amplitude = w.number("after_amplitude", ps.after_amplitude, 0, kHuge, false, "m");
    ps.after_frequency = w.number("after_frequency", ps.after_frequency, 0, kHuge, true, "Hz");
    return std::make_shared<body::ScheduledWaveLaw>(body::ScheduledWaveLaw::paper(length, wavelength, ps));
  }
  body::WaveLaw wave;
  wave.length = length;
  wave.wavelength = wavelength;
  wave.amplitude = w.required_number("amplitude", 0, kHuge, false, "m");
  wave.frequency = w.required_number("frequency", 0, kHuge, true, "Hz");
  const double p = w.number("p", 1.0, -kHuge, kHuge);
  const double q = w.number("q", 0.0, -kHuge, kHuge);
  const double kappa_bar = w.number("curvature", 0.0, -kHuge, kHuge, false, "1/m");
  if (!w.has("phases")) return std::make_shared<body::WaveCurvatureLaw>(wave, p, q, kappa_bar);
  const toml::array* arr = w.node("phases")->as_array();
  if (!arr || arr->empty()) w.fail("phases", "expected an array of { event, ramp, amplitude, frequency, wavelength, curvature, p, q } tables");
  std::vector<body::SchedulePhase> phases;
  for (std::size_t k = 0; k < arr->size(); ++k) {
    const toml::table* t = arr->get(k)->as_table();
    if (!t) w.fail("phases", "element " + std::to_string(k) + " is not a table");
    Section e(t, w.name() + ".phases[" + std::to_string(k) + "]", file, int(t->source().begin.line));
    body::SchedulePhase ph;
    ph.event = e.string("event").value_or("start");
    bool known = ph.event == "start";
    for (const BodyEventSpec& ev : b.events) known = known || ev.name == ph.event;
    if (!known) e.fail("event", "\"" + ph.event + "\" is neither \"start\" nor the name of a [[body.events]] entry");
    if (ph.event == "start" && k != 0) e.fail("event", "only the first phase may start at \"start\"");
    ph.ramp = e.number("ramp", 0.0, 0, kHuge, false, "s");
    ph.amplitude = e.number("amplitude", 0, kHuge, false, "m");
    ph.frequency = e.number("frequency", 0, kHuge, true, "Hz");
    ph.wavelength = e.number("wavelength", 0, kHuge, true, "m");
    ph.curvature = e.number("curvature", -kHuge, kHuge, false, "1/m");
    ph.p = e.number("p", -kHuge, kHuge);
    ph.q = e.number("q", -kHuge, kHuge);
    e.check_unused();
    phases.push_back(ph);
  }
  return std::make_shared<body::ScheduledWaveLaw>(wave, p, q, kappa_bar, phases);
}

}  // namespace

body::TriangleMesh generated_swimmer_shape(const std::string& shape, double length, int stations, int around) {
  if (shape == "eel") {
    body::TriangleMesh m = body::make_eel(length);
    body::require_closed(m, "eel");
    return m;
  }
  body::DolphinOptions o;
  o.length = length;
  o.stations = stations;
  o.around = around;
  return body::make_dolphin(o).mesh;
}

std::shared_ptr<body::Kinematics> read_swimming(Section& w, const std::string& file, const BodySpec& b, body::TriangleMesh mesh, double generated_length,
                                                double dx, std::shared_ptr<const body::Shape>& shape) {
  double length = generated_length;
  std::string name = b.shape_name;
  if (b.shape_name == "mesh") {
    // The swimmer's frame from the file's: x' along the axis from the head, y' the bending direction.
    auto head = w.vec3("head", "m");
    auto axis = w.vec3("axis");
    auto bending = w.vec3("bending");
    if (!head) w.fail("head", "missing: the head point of the midline, in the mesh file's coordinates times scale (m)");
    if (!axis) w.fail("axis", "missing: the midline's direction from the head to the tail");
    if (!bending) w.fail("bending", "missing: the direction the midline bends towards, normal to axis");
    const body::Vec3 h = vec(*head), ex = vec(*axis).normalized();
    body::Vec3 ey = vec(*bending);
    if (!(vec(*axis).norm() > 0) || !(ey.norm() > 0)) w.fail(vec(*axis).norm() > 0 ? "bending" : "axis", "must not be zero");
    ey = ey.normalized();
    if (std::abs(ex.dot(ey)) > 1e-6) w.fail("bending", fmt::format("must be normal to axis (their cosine is {:.3g})", ex.dot(ey)));
    const body::Vec3 ez = ex.cross(ey);
    double extent = 0;
    for (auto& v : mesh.vertices) {
      const body::Vec3 d = v - h;
      v = body::Vec3(d.dot(ex), d.dot(ey), d.dot(ez));
      extent = std::max(extent, v.x());
    }
    length = w.number("length", extent, 0, kHuge, true, "m");
    shape = std::make_shared<body::MeshShape>(mesh, name);
  }
  const std::string law_name = w.choice("law", {"wave", "anguilliform"}, "");
  if (law_name.empty()) w.fail("law", "missing: \"wave\" (the paper's law (26)-(28)) or \"anguilliform\" (Kern & Koumoutsakos 2006)");
  std::shared_ptr<body::SwimmingLaw> law;
  if (law_name == "wave") {
    law = read_wave_schedule(w, file, b, length);
  } else {
    law = std::make_shared<body::AnguilliformLaw>(length, w.required_number("period", 0, kHuge, true, "s"));
  }
  body::SwimmerOptions o;
  o.segments = int(w.integer("segments", 8, 100000).value_or(o.segments));
  // By default 8 samples per fluid cell of the body (a lattice half a cell apart), 2,000 to 20,000.
  const double cells = body::mesh_mass_properties(mesh).volume / (dx * dx * dx);
  const int by_grid = int(std::clamp(std::lround(8 * cells), 2000L, 20000L));
  o.samples = int(w.integer("samples", 100, 10000000).value_or(by_grid));
  w.check_unused();
  try {
    return std::make_shared<body::Swimmer>(std::move(mesh), length, law, name, o);
  } catch (const std::exception& e) {
    w.fail("law", e.what());
  }
}

}  // namespace leap::drivers
