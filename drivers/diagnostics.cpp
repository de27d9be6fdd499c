#include "diagnostics.hpp"

#include <cmath>
#include <vector>

namespace leap::drivers {

namespace {

// The water's centroid and mean velocity, and the air's connected components. Inside a body (volume
// fraction >= 1/2) is neither water nor air for the components: the air a body carries inside it
// must not join the cavity behind it.
void add_interface(Diagnostics& d, const lbm::FlowField& f, const Units& u, const lbm::Faces& faces) {
  std::vector<double> masked;
  if (!f.solid.empty()) {
    masked = f.phi;
    for (std::size_t k = 0; k < masked.size(); ++k)
      if (f.solid[k] >= 0.5) masked[k] = 1.0;
  }
  const auto itf = freesurface::diagnose_interface(f.nx, f.ny, f.nz, faces, f.solid.empty() ? f.phi : masked, f.ux, f.uy, f.uz);
  for (int a = 0; a < 3; ++a) {
    d.water_centroid[a] = itf.water.centroid[a] * u.dx;
    d.water_velocity[a] = u.velocity_to_si(itf.water.mean_velocity[a]);
  }
  d.air_components = itf.air_components;
}

}  // namespace

Diagnostics diagnose(const lbm::FlowField& f, const Units& u, const lbm::Faces& faces) {
  struct Plane {
    double mass = 0, ke = 0, umax2 = 0, mx = 0, my = 0, mz = 0, phase = 0, lo = 1e300, hi = -1e300;
    bool finite = true;
    std::array<int, 3> worst{0, 0, 0}, bad{-1, -1, -1};
  };
  const bool two_phase = !f.phi.empty();
  std::vector<Plane> planes(std::size_t(f.nz));
#pragma omp parallel for schedule(static)
  for (int z = 0; z < f.nz; ++z) {
    Plane p;
    for (int y = 0; y < f.ny; ++y)
      for (int x = 0; x < f.nx; ++x) {
        const std::size_t k = f.index(x, y, z);
        const double r = f.rho[k], a = f.ux[k], b = f.uy[k], c = f.uz[k];
        const double u2 = a * a + b * b + c * c;
        const double ph = two_phase ? f.phi[k] : 0.0;
        if (!std::isfinite(r) || !std::isfinite(u2) || !std::isfinite(ph)) {
          if (p.finite) p.bad = {x, y, z};
          p.finite = false;
          continue;
        }
        p.mass += r;
        p.phase += ph;
        p.lo = std::min(p.lo, ph);
        p.hi = std::max(p.hi, ph);
        p.ke += 0.5 * r * u2;
        p.mx += a;
        p.my += b;
        p.mz += c;
        if (u2 > p.umax2) {
          p.umax2 = u2;
          p.worst = {x, y, z};
        }
      }
    planes[std::size_t(z)] = p;
  }
  Diagnostics d;
  double mass = 0, ke = 0, umax2 = 0, m[3] = {0, 0, 0}, phase = 0, lo = 1e300, hi = -1e300;
  for (const Plane& p : planes) {
    mass += p.mass;
    phase += p.phase;
    lo = std::min(lo, p.lo);
    hi = std::max(hi, p.hi);
    ke += p.ke;
    m[0] += p.mx;
    m[1] += p.my;
    m[2] += p.mz;
    if (!p.finite && d.finite) {
      d.finite = false;
      d.worst_cell = p.bad;
    }
    if (d.finite && p.umax2 > umax2) {
      umax2 = p.umax2;
      d.worst_cell = p.worst;
    }
  }
  const double n = double(f.nx) * double(f.ny) * double(f.nz);
  d.mass = u.mass_to_si(mass);
  if (two_phase) {
    d.phase_volume = phase * u.dx * u.dx * u.dx;
    d.phi_min = lo;
    d.phi_max = hi;
    add_interface(d, f, u, faces);
  }
  d.kinetic_energy = u.energy_to_si(ke);
  d.max_lattice_velocity = std::sqrt(umax2);
  d.max_speed = u.velocity_to_si(d.max_lattice_velocity);
  for (int a = 0; a < 3; ++a) d.mean_velocity[a] = u.velocity_to_si(m[a] / n);
  return d;
}

}  // namespace leap::drivers
