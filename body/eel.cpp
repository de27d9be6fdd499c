#include "eel.hpp"

#include <cmath>
#include <stdexcept>

namespace leap::body {

TriangleMesh make_eel(double L, int stations, int around) {
  if (!(L > 0) || stations < 2 || around < 3) throw std::invalid_argument("make_eel: L > 0, stations >= 2, around >= 3");
  const double wh = 0.04 * L, sb = wh, a = 0.51 * L, b = 0.08 * L;  // Kern & Koumoutsakos (2006), via IBAMR eel3d
  const auto half_width = [&](double s) { return s < sb ? std::sqrt(std::max(2 * wh * s - s * s, 0.0)) : wh * (L - s) / (L - sb); };
  const auto half_height = [&](double s) { return b * std::sqrt(std::max(1 - (s - a) * (s - a) / (a * a), 0.0)); };
  TriangleMesh m;
  m.vertices.push_back(Vec3::Zero());  // head apex
  for (int i = 1; i <= stations; ++i) {
    // s = L (1 - cos(pi u)) / 2: rings close together where the radius changes fastest, at the ends.
    const double s = 0.5 * L * (1 - std::cos(M_PI * i / (stations + 1)));
    const double w = half_width(s), h = half_height(s);
    for (int j = 0; j < around; ++j) {
      const double th = 2 * M_PI * j / around;
      m.vertices.emplace_back(s, w * std::cos(th), h * std::sin(th));
    }
  }
  m.vertices.emplace_back(L, 0, 0);  // tail apex
  const int tail = int(m.vertices.size()) - 1;
  const auto ring = [&](int i, int j) { return 1 + (i - 1) * around + (j % around); };
  // Outward: with theta running from +y towards +z, the ring turns counter-clockwise seen from -x.
  for (int j = 0; j < around; ++j) m.faces.push_back({0, ring(1, j + 1), ring(1, j)});
  for (int i = 1; i < stations; ++i)
    for (int j = 0; j < around; ++j) {
      m.faces.push_back({ring(i, j), ring(i, j + 1), ring(i + 1, j + 1)});
      m.faces.push_back({ring(i, j), ring(i + 1, j + 1), ring(i + 1, j)});
    }
  for (int j = 0; j < around; ++j) m.faces.push_back({tail, ring(stations, j), ring(stations, j + 1)});
  return m;
}

}  // namespace leap::body
