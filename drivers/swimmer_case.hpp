#pragma once
// A swimmer in a case file (docs/case-format.md, [body.swimming]): the reference surface in the
// swimmer's frame (body/swimmer.hpp: head at the origin, midline along +x, bending towards +y) and
// its swimming law. shape = "dolphin" and "eel" are generated in that frame; a user's mesh is moved
// into it from the head point, the midline axis and the bending direction the case gives.
#include <memory>

#include "body/kinematics.hpp"
#include "body/mesh.hpp"
#include "case_spec.hpp"
#include "toml_reader.hpp"

namespace leap::drivers {

// The generated shapes of [body] shape = "dolphin" / "eel" at [body] length (m); the dolphin with
// `stations` rings of `around` vertices (the eel's grid is fixed).
body::TriangleMesh generated_swimmer_shape(const std::string& shape, double length, int stations = 200, int around = 200);

// [body.swimming] of a body whose reference mesh is `mesh` (file coordinates for shape = "mesh"):
// the Swimmer kinematics on a grid of spacing dx (m). For a mesh file, b.shape becomes the mesh in
// the swimmer's frame.
std::shared_ptr<body::Kinematics> read_swimming(Section& swimming, const std::string& file, const BodySpec& b, body::TriangleMesh mesh,
                                                double generated_length, double dx, std::shared_ptr<const body::Shape>& shape);

}  // namespace leap::drivers
