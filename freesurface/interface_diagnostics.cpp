#include "interface_diagnostics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace leap::freesurface {

InterfaceDiagnostics diagnose_interface(int nx, int ny, int nz, const lbm::Faces& faces, const std::vector<double>& phi,
                                        const std::vector<double>& ux, const std::vector<double>& uy,
                                        const std::vector<double>& uz) {
  InterfaceDiagnostics d;
  const int n[3] = {nx, ny, nz};
  auto idx = [&](int x, int y, int z) { return lbm::linear_index(x, y, z, nx, ny); };
  double sw[7] = {}, sa[7] = {};  // volume, centroid sums, velocity sums
  for (int z = 0; z < nz; ++z)
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x) {
        const std::size_t k = idx(x, y, z);
        const double w = std::clamp(phi[k], 0.0, 1.0), a = 1.0 - w;
        const double v[7] = {1, x + 0.5, y + 0.5, z + 0.5, ux[k], uy[k], uz[k]};
        for (int j = 0; j < 7; ++j) sw[j] += w * v[j], sa[j] += a * v[j];
      }
  auto fill = [](PhaseStats& s, const double* t) {
    s.volume = t[0];
    if (t[0] <= 0) return;
    for (int a = 0; a < 3; ++a) s.centroid[a] = t[1 + a] / t[0], s.mean_velocity[a] = t[4 + a] / t[0];
  };
  fill(d.water, sw);
  fill(d.air, sa);

  // Air components by depth-first search with unwrapped coordinates.
  const std::size_t cells = phi.size();
  std::vector<int32_t> label(cells, -1);
  std::vector<std::array<int, 3>> stack;
  const bool periodic[3] = {faces[0].type == lbm::FaceType::periodic, faces[2].type == lbm::FaceType::periodic,
                            faces[4].type == lbm::FaceType::periodic};
  for (int z = 0; z < nz; ++z)
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x) {
        const std::size_t k0 = idx(x, y, z);
        if (label[k0] >= 0 || phi[k0] >= 0.5) continue;
        const int id = int(d.air_components.size());
        AirComponent comp;
        double sum[3] = {0, 0, 0};
        label[k0] = id;
        stack.assign(1, {x, y, z});
        while (!stack.empty()) {
          const std::array<int, 3> p = stack.back();  // unwrapped position
          stack.pop_back();
          ++comp.cells;
          for (int a = 0; a < 3; ++a) sum[a] += p[a] + 0.5;
          for (int a = 0; a < 3; ++a)
            for (int s = -1; s <= 1; s += 2) {
              std::array<int, 3> q = p;
              q[a] += s;
              int w[3] = {q[0], q[1], q[2]};
              bool inside = true;
              for (int b = 0; b < 3; ++b) {
                const int m = ((w[b] % n[b]) + n[b]) % n[b];
                if (m != w[b] && !periodic[b]) inside = false;
                w[b] = m;
              }
              if (!inside) continue;
              const std::size_t kq = idx(w[0], w[1], w[2]);
              if (label[kq] >= 0 || phi[kq] >= 0.5) continue;
              label[kq] = id;
              stack.push_back(q);
            }
        }
        for (int a = 0; a < 3; ++a) {
          double c = sum[a] / double(comp.cells);
          if (periodic[a]) c = std::fmod(std::fmod(c, n[a]) + n[a], n[a]);
          comp.centroid[a] = c;
        }
        d.air_components.push_back(comp);
      }
  std::stable_sort(d.air_components.begin(), d.air_components.end(),
                   [](const AirComponent& a, const AirComponent& b) { return a.cells > b.cells; });
  return d;
}

}  // namespace leap::freesurface
