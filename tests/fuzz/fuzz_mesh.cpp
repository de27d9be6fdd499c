// Fuzz target: the mesh loader and the checks that a [body] mesh passes before any compute
// (load_mesh through assimp, the vertex welding, the topology, require_closed with its orientation
// repair, the mass properties, the shape's tree and signed distance). The first input byte picks the
// file type (0 STL, 1 OBJ, 2 PLY, 3 OFF, modulo 4); the rest is the file. A bad mesh must end in
// MeshError; anything else that escapes (another exception, a crash, a sanitizer report, a hang) is
// a bug.
// Built with libFuzzer by `./make.sh fuzz`, which fuzzes STL and OBJ, the formats LEAP reads itself
// (body/mesh_readers.hpp). PLY and OFF go to assimp, whose parsers trust the element counts of a
// header (an OFF file asking for 4e9 faces took over 2 GB): the fuzzer skips them (LEAP_LIBFUZZER),
// and replay.cpp runs the regression inputs of every type in ctest.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "body/mesh.hpp"
#include "fuzz_dir.hpp"


extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const FuzzDir tmp("mesh");
  if (size < 1) return 0;
  static const char* const kTypes[] = {"stl", "obj", "ply", "off"};
  const int type = data[0] % 4;
#ifdef LEAP_LIBFUZZER
  if (type >= 2) return -1;  // not fuzzed (header comment); -1: not added to the corpus
#endif
  const std::filesystem::path file = tmp.dir / (std::string("mesh.") + kTypes[type]);
  {
    std::ofstream f(file, std::ios::binary | std::ios::trunc);
    f.write(reinterpret_cast<const char*>(data + 1), std::streamsize(size - 1));
  }
  try {
    leap::body::TriangleMesh m = leap::body::load_mesh(file, 1.0);
    const leap::body::MeshTopology t = leap::body::mesh_topology(m);
    if (t.faces <= 0) __builtin_trap();  // load_mesh refuses a file without triangles
    leap::body::require_closed(m, file.string());
    const leap::body::MassProperties p = leap::body::mesh_mass_properties(m);
    if (!(p.volume > 0) || !std::isfinite(p.volume)) __builtin_trap();  // a closed, outward mesh encloses volume
    // The body's shape as the coupling uses it: the tree and the signed distance.
    const leap::body::MeshShape shape(std::move(m), "fuzz");
    const leap::body::Aabb box = shape.bounds();
    const leap::body::Vec3 d = box.hi - box.lo;
    const leap::body::Vec3 probes[3] = {0.5 * (box.lo + box.hi), box.lo - d, box.hi + d};
    for (const leap::body::Vec3& q : probes)
      if (std::isnan(shape.signed_distance(q))) __builtin_trap();
    if (!(shape.signed_distance(box.hi + d) > 0)) __builtin_trap();  // outside the bounding box is outside
  } catch (const leap::body::MeshError&) {
    // a refusal with its message: the expected outcome for a bad mesh
  }
  std::error_code ec;
  std::filesystem::remove(file, ec);
  return 0;
}
