#pragma once
// The anguilliform swimmer's body of Kern & Koumoutsakos (2006, J. Exp. Biol. 209, 4841), as given
// with the IBAMR eel benchmarks (reference/swimmer_kinematics_benchmarks.csv): elliptical sections
// with the half-width (in the bending direction)
//   w(s) = sqrt(2 w_h s - s^2) for s < s_b = w_h,   w_h (L - s) / (L - s_b) beyond,   w_h = 0.04 L,
// and the half-height h(s) = 0.08 L sqrt(1 - ((s - 0.51 L) / 0.51 L)^2). (The source gives the height
// as "height"; LEAP reads it as the half-axis, like the width.)
// Frame as the swimmer expects it (swimmer.hpp): the head at x = 0, the tail at x = L, bending in
// x-y (y lateral), z the height.
#include "mesh.hpp"

namespace leap::body {

// stations: rings between the head and tail apexes (clustered towards both ends); around: vertices
// per ring. The result is closed and outward oriented.
TriangleMesh make_eel(double length, int stations = 160, int around = 48);

}  // namespace leap::body
