// Fuzz target: the case-file reader and every check that `leap check` makes before any compute
// (read_case with its mesh loading, the unit conversion and its refusals, the memory estimate, the
// printed description). A malformed or out-of-range case must end in CaseError (exit 2 in `leap`);
// anything else that escapes (another exception, a crash, a sanitizer report, a hang) is a bug.
// Built with libFuzzer by `./make.sh fuzz`; replay.cpp runs the same function over the regression
// inputs in ctest.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "drivers/case_spec.hpp"
#include "drivers/memory.hpp"
#include "drivers/toml_reader.hpp"
#include "drivers/units.hpp"
#include "fuzz_dir.hpp"

namespace {

// A closed box (2 x 1 x 0.5 m, outward triangles) that a fuzzed case may name as [body] file.
constexpr const char* kBoxStl = R"(solid box
facet normal 0 0 -1
outer loop
vertex 0 0 0
vertex 0 1 0
vertex 2 1 0
endloop
endfacet
facet normal 0 0 -1
outer loop
vertex 0 0 0
vertex 2 1 0
vertex 2 0 0
endloop
endfacet
facet normal 0 0 1
outer loop
vertex 0 0 0.5
vertex 2 0 0.5
vertex 2 1 0.5
endloop
endfacet
facet normal 0 0 1
outer loop
vertex 0 0 0.5
vertex 2 1 0.5
vertex 0 1 0.5
endloop
endfacet
facet normal 0 -1 0
outer loop
vertex 0 0 0
vertex 2 0 0
vertex 2 0 0.5
endloop
endfacet
facet normal 0 -1 0
outer loop
vertex 0 0 0
vertex 2 0 0.5
vertex 0 0 0.5
endloop
endfacet
facet normal 0 1 0
outer loop
vertex 0 1 0
vertex 0 1 0.5
vertex 2 1 0.5
endloop
endfacet
facet normal 0 1 0
outer loop
vertex 0 1 0
vertex 2 1 0.5
vertex 2 1 0
endloop
endfacet
facet normal -1 0 0
outer loop
vertex 0 0 0
vertex 0 0 0.5
vertex 0 1 0.5
endloop
endfacet
facet normal -1 0 0
outer loop
vertex 0 0 0
vertex 0 1 0.5
vertex 0 1 0
endloop
endfacet
facet normal 1 0 0
outer loop
vertex 2 0 0
vertex 2 1 0
vertex 2 1 0.5
endloop
endfacet
facet normal 1 0 0
outer loop
vertex 2 0 0
vertex 2 1 0.5
vertex 2 0 0.5
endloop
endfacet
endsolid box
)";

// The case directory: case.toml (the input) next to the box.
struct CaseDir : FuzzDir {
  CaseDir() : FuzzDir("case") { std::ofstream(dir / "box.stl") << kBoxStl; }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const CaseDir tmp;
  {
    std::ofstream f(tmp.dir / "case.toml", std::ios::binary | std::ios::trunc);
    f.write(reinterpret_cast<const char*>(data), std::streamsize(size));
  }
  try {
    const leap::drivers::CaseSpec c = leap::drivers::read_case(tmp.dir);
    const leap::drivers::Conversion v = leap::drivers::derive_conversion(c);
    const leap::drivers::MemoryNeed need = leap::drivers::memory_needed(c);
    const std::string text = leap::drivers::describe(c, v) + need.text;
    if (text.empty() || !(need.total > 0)) __builtin_trap();  // a valid case describes itself and needs memory
    leap::drivers::check_memory(c);  // refuses (CaseError) what does not fit, saying what would
  } catch (const leap::drivers::CaseError&) {
    // a refusal with its message: the expected outcome for a bad case
  }
  return 0;
}
