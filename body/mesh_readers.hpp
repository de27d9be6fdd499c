#pragma once
// LEAP's own readers of the two formats that bodies come in most: STL, binary and ASCII (the
// StereoLithography format of 3D Systems: an 80-byte header, a uint32 triangle count and 50 bytes
// per triangle; or "solid", facets of three vertices, "endsolid"), and Wavefront OBJ (v and f
// lines; 1-based or negative, relative, vertex numbers; polygons as fans). They check every count
// and index against the file and name the line of an error; assimp, which reads the other formats,
// trusts the counts of a file header (a corrupt one made it abort or ask for 61 GB, found by the
// fuzz target of tests/fuzz/).
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "mesh.hpp"

namespace leap::body {

struct RawMesh {  // as read: not welded, one vertex per triangle corner in STL
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> faces;
};

std::string read_file_bytes(const std::filesystem::path& file);  // throws MeshError
RawMesh read_stl(const std::string& bytes, const std::string& name);  // throws MeshError naming `name`
RawMesh read_obj(const std::string& bytes, const std::string& name);

}  // namespace leap::body
