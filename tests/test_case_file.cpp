// Bad input stops before any compute with a message naming the file, the line and the key.
#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <regex>
#include <limits>
#include <array>

#include "case_files.hpp"
#include "drivers/case_spec.hpp"
#include "drivers/model.hpp"
#include "drivers/output.hpp"
#include "drivers/toml_reader.hpp"
#include "drivers/units.hpp"

using namespace leap::drivers;
namespace fs = std::filesystem;

namespace {

const char* kValid = R"([case]
name = "t"
[domain]
cells = [8, 8, 1]
dx = 0.001
[fluid]
kinematic_viscosity = 1e-6
[time]
peak_speed = 0.01
lattice_velocity = 0.05
end_time = 1.0
[boundary]
x_min = "periodic"
x_max = "periodic"
y_min = "no_slip"
y_max = { type = "moving_wall", velocity = [0.01, 0, 0] }
z_min = "periodic"
z_max = "periodic"
)";

fs::path write_case(const std::string& name, const std::string& text) { return leap::tests::write_case("case_test", name, text); }

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto p = s.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  return s.replace(p, from.size(), to);
}

// Reads (and converts) the case; returns the error message, or "" if it is accepted.
std::string error_of(const std::string& name, const std::string& text, const std::vector<std::string>& sets = {}) {
  try {
    const CaseSpec c = read_case(write_case(name, text), sets);
    derive_conversion(c);
  } catch (const CaseError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(CaseFile, ValidCaseIsAcceptedInSIUnits) {
  const CaseSpec c = read_case(write_case("valid", kValid));
  EXPECT_EQ(c.cells, (std::array<int, 3>{8, 8, 1}));
  EXPECT_DOUBLE_EQ(c.faces[3].velocity[0], 0.01);
  EXPECT_EQ(c.faces[2].type, leap::lbm::FaceType::no_slip);
}

TEST(CaseFile, MalformedTomlNamesFileAndLine) {
  const std::string e = error_of("malformed", replace(kValid, "dx = 0.001", "dx = = 0.001"));
  EXPECT_NE(e.find("case.toml:5"), std::string::npos) << e;
  EXPECT_NE(e.find("malformed TOML"), std::string::npos) << e;
}

TEST(CaseFile, UnknownKeyNamesLineAndKey) {
  const std::string e = error_of("unknown", replace(kValid, "dx = 0.001", "dx = 0.001\ndxx = 2"));
  EXPECT_NE(e.find("case.toml:6"), std::string::npos) << e;
  EXPECT_NE(e.find("[domain] dxx"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key"), std::string::npos) << e;
}

TEST(CaseFile, UnknownSectionIsAnError) {
  const std::string e = error_of("section", std::string(kValid) + "[fluidz]\ndensity = 3\n");
  EXPECT_NE(e.find("case.toml:19"), std::string::npos) << e;
  EXPECT_NE(e.find("fluidz"), std::string::npos) << e;
}

TEST(CaseFile, TwoPhaseCaseNeedsBothFluidsAndAWaterRegion) {
  std::string tp = replace(kValid, "[fluid]\nkinematic_viscosity = 1e-6\n",
                           "[fluids]\nwater = { density = 1000.0, dynamic_viscosity = 1e-3 }\nsurface_tension = 1e-5\n");
  const std::string e = error_of("tp_air", tp);
  EXPECT_NE(e.find("[fluids] air: missing fluid"), std::string::npos) << e;
  tp = replace(tp, "surface_tension", "air = { density = 1.2, dynamic_viscosity = 1.8e-5 }\nsurface_tension");
  const std::string w = error_of("tp_water", tp);
  EXPECT_NE(w.find("[initial] water"), std::string::npos) << w;
  const std::string ok = error_of("tp_ok", tp + "[initial.water]\nshapes = [{ type = \"sphere\", center = [0.004, 0.004, 0.0005], radius = 0.002 }]\n");
  EXPECT_EQ(ok, "");
  const std::string bad = error_of("tp_shape", tp + "[initial.water]\nshapes = [{ type = \"sphere\", centre = [0, 0, 0], radius = 1 }]\n");
  EXPECT_NE(bad.find("shapes[0]"), std::string::npos) << bad;
  // Real water's 0.07 N/m on this grid and time step is 1.75 in lattice units: beyond the capillary
  // time-step limit, refused before any compute with the key that fixes dt.
  const std::string cap = error_of("tp_cap", replace(tp, "surface_tension = 1e-5", "surface_tension = 0.07") +
                                                 "[initial.water]\nshapes = [{ type = \"sphere\", center = [0.004, 0.004, 0.0005], radius = 0.002 }]\n");
  EXPECT_NE(cap.find("capillary time-step limit"), std::string::npos) << cap;
  EXPECT_NE(cap.find("[time]"), std::string::npos) << cap;
  // [initial] pressure: "balanced" or "hydrostatic" for two-phase cases, unknown for one fluid.
  const std::string drop = "[initial.water]\nshapes = [{ type = \"sphere\", center = [0.004, 0.004, 0.0005], radius = 0.002 }]\n";
  EXPECT_EQ(error_of("tp_p_ok", tp + "[initial]\npressure = \"hydrostatic\"\n" + drop), "");
  const std::string choice = error_of("tp_p_bad", tp + "[initial]\npressure = \"zero\"\n" + drop);
  EXPECT_NE(choice.find("pressure"), std::string::npos) << choice;
  EXPECT_NE(choice.find("balanced"), std::string::npos) << choice;
  const std::string single = error_of("sp_p", std::string(kValid) + "[initial]\npressure = \"balanced\"\n");
  EXPECT_NE(single.find("pressure"), std::string::npos) << single;
}

TEST(CaseFile, WrongTypeNamesKey) {
  const std::string e = error_of("type", replace(kValid, "dx = 0.001", "dx = \"fine\""));
  EXPECT_NE(e.find("case.toml:5: [domain] dx: expected a number"), std::string::npos) << e;
}

TEST(CaseFile, OutOfRangeValueNamesRange) {
  const std::string e = error_of("range", replace(kValid, "kinematic_viscosity = 1e-6", "kinematic_viscosity = -1e-6"));
  EXPECT_NE(e.find("case.toml:7: [fluid] kinematic_viscosity"), std::string::npos) << e;
  EXPECT_NE(e.find("outside the allowed range"), std::string::npos) << e;
}

TEST(CaseFile, MissingRequiredKeyIsNamed) {
  const std::string e = error_of("missing", replace(kValid, "end_time = 1.0\n", ""));
  EXPECT_NE(e.find("[time] end_time: missing required key"), std::string::npos) << e;
  EXPECT_NE(e.find("case.toml:8"), std::string::npos) << e;  // line of [time]
}

TEST(CaseFile, BadChoiceListsAllowedValues) {
  const std::string e = error_of("choice", replace(kValid, "y_min = \"no_slip\"", "y_min = \"noslip\""));
  EXPECT_NE(e.find("case.toml:15: [boundary] y_min"), std::string::npos) << e;
  EXPECT_NE(e.find("\"no_slip\""), std::string::npos) << e;
}

TEST(CaseFile, UnpairedPeriodicFaceIsRefused) {
  const std::string e = error_of("pair", replace(kValid, "x_max = \"periodic\"", "x_max = \"no_slip\""));
  EXPECT_NE(e.find("case.toml:14: [boundary] x_max"), std::string::npos) << e;
  EXPECT_NE(e.find("pairs"), std::string::npos) << e;
}

TEST(CaseFile, MissingCaseFileIsNamed) {
  const fs::path dir = fs::temp_directory_path() / "leap_case_test_empty";
  fs::create_directories(dir);
  fs::remove(dir / "case.toml");
  try {
    read_case(dir);
    FAIL() << "accepted a directory without case.toml";
  } catch (const CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("case.toml: missing file"), std::string::npos) << e.what();
  }
}

TEST(CaseFile, UnstableParametersAreRefusedWithLine) {
  // u_lat = 0.5 of the peak speed is beyond the guard (0.35) and near the speed of sound.
  const std::string e = error_of("unstable", replace(kValid, "lattice_velocity = 0.05", "dt = 0.05"));
  EXPECT_NE(e.find("case.toml:10: [time]"), std::string::npos) << e;
  EXPECT_NE(e.find("unstable parameters"), std::string::npos) << e;
}

TEST(CaseFile, SetOverridesAndReportsItsOrigin) {
  const CaseSpec c = read_case(write_case("set", kValid), {"domain.dx=0.002", "lattice.collision=\"trt\""});
  EXPECT_DOUBLE_EQ(c.dx, 0.002);
  EXPECT_EQ(c.collision, leap::lbm::CollisionKind::trt);
  const std::string e = error_of("set_bad", kValid, {"domain.dx=-1"});
  EXPECT_NE(e.find("--set domain.dx"), std::string::npos) << e;
  const std::string u = error_of("set_unknown", kValid, {"domain.spacing=1"});
  EXPECT_NE(u.find("[domain] spacing: unknown key"), std::string::npos) << u;
  const std::string t = error_of("set_unstable", kValid, {"time.lattice_velocity=0.45"});
  EXPECT_NE(t.find("--set time.lattice_velocity: [time] lattice_velocity: unstable parameters"), std::string::npos) << t;
  const std::string sec = error_of("set_section", kValid, {"fluidz.density=3"});
  EXPECT_NE(sec.find("--set fluidz.density"), std::string::npos) << sec;
}

TEST(CaseFile, SizeMustBeWholeMultipleOfDx) {
  const std::string e = error_of("size", replace(kValid, "cells = [8, 8, 1]", "size = [0.0085, 0.008, 0.001]"));
  EXPECT_NE(e.find("[domain] size"), std::string::npos) << e;
  EXPECT_NE(e.find("whole multiple"), std::string::npos) << e;
}

TEST(CaseFile, BodyIsCheckedBeforeAnyCompute) {
  const std::string slab = replace(kValid, "z_min = \"periodic\"\nz_max = \"periodic\"", "z_min = \"free_slip\"\nz_max = \"free_slip\"");
  const std::string tp = replace(slab, "[fluid]\nkinematic_viscosity = 1e-6\n",
                                 "[fluids]\nwater = { density = 1000.0, dynamic_viscosity = 1e-3 }\n"
                                 "air = { density = 1.2, dynamic_viscosity = 1.8e-5 }\nsurface_tension = 1e-5\n") +
                         "[initial.water]\nshapes = [{ type = \"sphere\", center = [0.004, 0.004, 0.0005], radius = 0.002 }]\n";
  const std::string sphere = "[body]\nshape = \"sphere\"\nradius = 0.002\ndensity = 1140.0\nposition = [0.004, 0.004, 0.0005]\n";
  EXPECT_EQ(error_of("body_ok", tp + sphere), "");
  const fs::path dir = write_case("body_read", tp + sphere + "contact_angle = 120.0\ntranslation = [\"fixed\", \"free\", \"fixed\"]\n"
                                                              "events = [{ name = \"down\", axis = \"y\", level = 0.001, direction = \"down\" }]\n");
  const CaseSpec c = read_case(dir);
  ASSERT_TRUE(c.body);
  EXPECT_EQ(c.body->translation[0], "fixed");
  EXPECT_EQ(c.body->events.size(), 1u);
  EXPECT_EQ(c.body->events[0].direction, -1);
  EXPECT_NEAR(c.body->shape->mass_properties().volume, 4.0 / 3.0 * M_PI * 8e-9, 1e-20);
  EXPECT_EQ(c.body->wall, "no_slip");  // the default
  EXPECT_EQ(read_case(write_case("body_slip", tp + sphere + "wall = \"free_slip\"\n")).body->wall, "free_slip");
  const std::string wall = error_of("body_wall", tp + sphere + "wall = \"slippery\"\n");
  EXPECT_NE(wall.find("wall"), std::string::npos) << wall;
  EXPECT_NE(wall.find("free_slip"), std::string::npos) << wall;  // the allowed values are listed
  // Missing key, bad position, a fixed axis with a velocity, an unknown key, a body in a one-fluid case.
  const std::string miss = error_of("body_miss", tp + "[body]\nshape = \"sphere\"\ndensity = 1.0\nposition = [0.004, 0.004, 0.0005]\n");
  EXPECT_NE(miss.find("radius"), std::string::npos) << miss;
  const std::string out = error_of("body_out", tp + replace(sphere, "[0.004, 0.004, 0.0005]", "[0.004, 0.1, 0.0005]"));
  EXPECT_NE(out.find("must lie in the domain"), std::string::npos) << out;
  const std::string fixed = error_of("body_fixed", tp + sphere + "translation = [\"fixed\", \"free\", \"free\"]\nvelocity = [1.0, 0, 0]\n");
  EXPECT_NE(fixed.find("fixed"), std::string::npos) << fixed;
  const std::string unknown = error_of("body_key", tp + sphere + "colour = \"red\"\n");
  EXPECT_NE(unknown.find("colour"), std::string::npos) << unknown;
  // One fluid with a body: the case stays one fluid; the model runs it with the two-phase kernel,
  // phi = 1 (central moments only).
  const CaseSpec one = read_case(write_case("body_one", slab + sphere));
  EXPECT_FALSE(one.two_phase);
  EXPECT_TRUE(runs_two_phase_kernel(one));
  const CaseSpec kernel = one_fluid_as_two_phase(one);
  ASSERT_TRUE(kernel.two_phase);
  EXPECT_TRUE(kernel.two_phase->one_fluid);
  EXPECT_DOUBLE_EQ(kernel.two_phase->light_density, kernel.two_phase->heavy_density);
  const std::string bgk = error_of("body_bgk", slab + "[lattice]\ncollision = \"bgk\"\n" + sphere);
  EXPECT_NE(bgk.find("central-moment"), std::string::npos) << bgk;
  // A mesh that is not watertight is refused with the file, the key, the line and the counts.
  const std::string mesh_body = "[body]\nshape = \"mesh\"\nfile = \"" + std::string(LEAP_TEST_DATA) +
                                "/meshes/atlantis_dolphin_rest.obj\"\nscale = 1e-6\ndensity = 1000.0\nposition = [0.004, 0.004, 0.0005]\n";
  const std::string open = error_of("body_mesh", tp + mesh_body);
  EXPECT_NE(open.find("file"), std::string::npos) << open;
  EXPECT_NE(open.find("29 boundary edges"), std::string::npos) << open;
  const std::size_t at = open.find("case.toml:");  // file:line: (no std::regex: GCC 12 -Wmaybe-uninitialized under ASan)
  EXPECT_TRUE(at != std::string::npos && std::isdigit(static_cast<unsigned char>(open[at + 10]))) << open;
  const std::string missing = error_of("body_nomesh", tp + replace(mesh_body, "atlantis_dolphin_rest.obj", "nothing.stl"));
  EXPECT_NE(missing.find("no such file"), std::string::npos) << missing;
  EXPECT_EQ(error_of("body_fish", tp + replace(replace(mesh_body, "atlantis_dolphin_rest.obj", "blub_fish_low_resolution.obj"),
                                               "scale = 1e-6", "scale = 1e-3")), "");
  // A body is not mapped across a periodic face: `leap check` and `leap run` refuse one that reaches
  // across one at the start (the sphere, 4 mm across, in the 1 mm periodic z of kValid; or moved to
  // 1 mm from the periodic x face), with the key and its line (check_body_start).
  const auto start_error = [&](const std::string& name, const std::string& text) -> std::string {
    try {
      check_body_start(read_case(write_case(name, text)));
    } catch (const CaseError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(start_error("body_slab", slab + sphere), "");  // free-slip z faces
  const std::string across = start_error("body_across_z", std::string(kValid) + sphere);
  EXPECT_NE(across.find("[body] position"), std::string::npos) << across;
  EXPECT_NE(across.find("periodic faces of z"), std::string::npos) << across;
  EXPECT_NE(across.find("case.toml:"), std::string::npos) << across;
  const std::string across_x = start_error("body_across_x", tp + replace(sphere, "[0.004, 0.004, 0.0005]", "[0.001, 0.004, 0.0005]"));
  EXPECT_NE(across_x.find("periodic faces of x"), std::string::npos) << across_x;
  EXPECT_NE(across_x.find("x from -0.001 to 0.003 m"), std::string::npos) << across_x;
  EXPECT_EQ(start_error("body_inside_x", tp + replace(sphere, "[0.004, 0.004, 0.0005]", "[0.0021, 0.004, 0.0005]")), "");
  // Velocity (inflow/outflow) faces: normal velocity only.
  const std::string vf = error_of("vface", replace(tp, "x_min = \"periodic\"\nx_max = \"periodic\"",
                                                   "x_min = { type = \"velocity\", velocity = [0.01, 0.001, 0] }\nx_max = \"free_slip\""));
  EXPECT_NE(vf.find("normal to the face only"), std::string::npos) << vf;
}

// summary.json of a run that blew up holds non-finite numbers (a water centroid of NaN, a body's
// velocity): they are written as null, so that the file stays JSON that python's json module and
// the validation scripts read. (Written as "-nan" before: json.load failed on a blown-up run's
// summary, measured on a sphere-entry run at interface width 3.)
TEST(SummaryJson, NonFiniteNumbersAreWrittenAsNull) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  JsonObject j;
  j.add("scalar", nan).add("vector", std::array<double, 3>{1.5, -nan, inf}).add("fine", std::array<double, 3>{0.25, -2.0, 3e-9});
  const std::string s = j.str(2);
  EXPECT_NE(s.find("\"scalar\": null"), std::string::npos) << s;
  EXPECT_NE(s.find("\"vector\": [1.5, null, null]"), std::string::npos) << s;
  EXPECT_NE(s.find("\"fine\": [0.25, -2, 3e-09]"), std::string::npos) << s;
  EXPECT_EQ(s.find("nan"), std::string::npos) << s;
  EXPECT_EQ(s.find("inf"), std::string::npos) << s;
}

// [presets.NAME]: --preset merges its keys over the case before --set; an unknown preset names the
// ones the case has; without --preset the table is ignored.
TEST(CaseFile, PresetsApplyTheirKeysBeforeSet) {
  const std::string text = std::string(kValid) + "[presets.fine]\ndomain.dx = 0.0005\ntime.end_time = 2.0\n[presets.plain]\n";
  const fs::path dir = write_case("presets", text);
  EXPECT_DOUBLE_EQ(read_case(dir).dx, 0.001);
  const CaseSpec fine = read_case(dir, {}, "fine");
  EXPECT_DOUBLE_EQ(fine.dx, 0.0005);
  EXPECT_DOUBLE_EQ(fine.end_time, 2.0);
  EXPECT_DOUBLE_EQ(read_case(dir, {"time.end_time=3.0"}, "fine").end_time, 3.0);  // --set after the preset
  EXPECT_DOUBLE_EQ(read_case(dir, {}, "plain").dx, 0.001);
  std::string e;
  try {
    read_case(dir, {}, "coarse");
  } catch (const CaseError& x) {
    e = x.what();
  }
  EXPECT_NE(e.find("--preset coarse"), std::string::npos) << e;
  EXPECT_NE(e.find("fine, plain"), std::string::npos) << e;
  const std::string bad = error_of("preset_key", std::string(kValid) + "[presets.fine]\ndomain.dxx = 0.0005\n");
  EXPECT_EQ(bad, "");  // not applied without --preset
  std::string e2;
  try {
    read_case(write_case("preset_key2", std::string(kValid) + "[presets.fine]\ndomain.dxx = 0.0005\n"), {}, "fine");
  } catch (const CaseError& x) {
    e2 = x.what();
  }
  EXPECT_NE(e2.find("[domain] dxx"), std::string::npos) << e2;
  EXPECT_NE(e2.find("unknown key"), std::string::npos) << e2;
}
