#pragma once
// `leap mesh info FILE [--scale S] [--density RHO]`: what LEAP sees in a mesh file.
#include <filesystem>
#include <ostream>

namespace leap::drivers {

// Prints counts, watertightness, orientation, volume, centre of mass and inertia to out; problems
// to err. Returns 0 for a closed, consistently oriented mesh, 1 otherwise (and when the file cannot
// be read).
int mesh_info(const std::filesystem::path& file, double scale, double density, std::ostream& out, std::ostream& err);

}  // namespace leap::drivers
