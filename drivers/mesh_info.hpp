#pragma once
// `leap mesh info FILE [--scale S] [--density RHO]`: what LEAP sees in a mesh file.
// `leap mesh dolphin [--length L] [--stations N] [--around M] [--out FILE]`: writes the parametric
// dolphin (body/dolphin.hpp) as a binary STL and prints what `mesh info` prints plus its shape
// numbers next to their targets.
#include <filesystem>
#include <ostream>
#include <string>

#include "body/dolphin.hpp"

namespace leap::drivers {

// Prints counts, watertightness, orientation, volume, centre of mass and inertia to out; problems
// to err. Returns 0 for a closed, consistently oriented mesh, 1 otherwise (and when the file cannot
// be read).
int mesh_info(const std::filesystem::path& file, double scale, double density, std::ostream& out, std::ostream& err);

// Binary STL (3D Systems' StereoLithography format: an 80-byte header, a little-endian uint32
// triangle count, then per triangle 12 little-endian float32, the unit normal and the three
// vertices, and a zero uint16). header: up to 80 characters, not starting with "solid" (readers take
// that for ASCII). Throws std::runtime_error naming the file when it cannot be written.
void write_binary_stl(const body::TriangleMesh& mesh, const std::filesystem::path& file, const std::string& header);

// Returns mesh_info's status on the written file.
int mesh_dolphin(const body::DolphinOptions& options, const std::filesystem::path& file, std::ostream& out,
                 std::ostream& err);

}  // namespace leap::drivers
