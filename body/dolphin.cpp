#include "dolphin.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <stdexcept>
#include <string>

namespace leap::body {

namespace {

// Shape knots, non-dimensional by L: station, full width (z), full height (y), height of the
// section's centre.
struct Knot {
  double s, width, height, centre_y;
};

// The head, rostrum tip to the first station (LEAP's design, read off the head of the atlantis
// model of the stations: its rostrum tip lies 0.023 L below the body axis and is blunt, 0.026 L
// wide and 0.018 L high 0.005 L behind the tip; its beak is about 0.04 L wide and 0.02-0.03 L high
// to 0.045 L; the melon rises behind it to a top 0.044 L above the axis at 0.12 L; the lower jaw
// reaches 0.05 L below it, 0.1 L wide, at 0.15 L).
constexpr Knot kHead[] = {{0.000, 0.000, 0.000, -0.022}, {0.005, 0.024, 0.017, -0.0215},
                          {0.045, 0.038, 0.030, -0.020}, {0.075, 0.055, 0.075, -0.010},
                          {0.130, 0.095, 0.105, -0.004}, {0.200, 0.128, 0.140, -0.002}};

// What the targets (dolphin.hpp) change against kDolphinStations, row by row: the station moved to
// s, the width and the height multiplied. The stations alone give a fineness of 5.7 (1 / 0.176),
// the thickest section at 0.483 L and a tail stock about as wide as high (height / width 1.1-1.2):
//  - the thickest row moved forward to 0.42 L (Fish & Rohr 1999: 0.35-0.45 L), 8% higher (fineness
//    5.26; Fish & Rohr 1999: 4.5-5.5) and 3% narrower (with the fins, 0.316 m^3 at 3 m);
//  - the first row 14% higher, so that the body grows steadily to its thickest section;
//  - the tail stock rows 35-50% narrower (height / width >= 1.9 over 0.8-0.9 L), the last one also
//    15% lower, where the flukes begin.
struct StationChange {
  double s, width_factor, height_factor;
};
constexpr StationChange kStationChanges[] = {{0.285, 1.00, 1.14}, {0.420, 0.97, 1.08},
                                             {0.665, 1.00, 1.00}, {0.777, 0.65, 1.00},
                                             {0.867, 0.55, 1.00}, {0.920, 0.50, 0.85}};
static_assert(std::size(kStationChanges) == kDolphinStations.size());

// The fluke notch (LEAP's choice): a blunt trailing edge 0.006 L (18 mm at 3 m) high at the centre,
// the notch 0.02 L wide before the flukes are added.
constexpr Knot kNotch{1.000, 0.020, 0.006, 0.000};

// Body sections are ellipses (LEAP's choice: the super-ellipse |y/b|^n + |z/a|^n = 1 with n = 2),
// parametrised by t: 0 at the belly, pi/2 at +z, pi at the back.

// A fin: the section curve pushed out along an in-plane direction d (unit, (y, z)) by
// h(s) w(t): w = 1 on the plateau |t - angle| <= plateau, smoothly to 0 over the flare beyond
// (the fin's root, thicker than its tip), within the half of the section that faces d, so the curve
// stays simple; h rises as sin^2 from the root's leading end to the peak and falls as the square of
// the distance to its trailing end (a concave, swept-back trailing edge), zero at both ends.
// An airfoil fin's plateau and flare shrink towards both ends of its root as the NACA 00xx
// thickness form (the fin thin at its leading and trailing edges, thickest at 30% of its root).
struct Fin {
  double start, peak, end;  // stations / L
  double height;            // / L, at the peak
  double angle, plateau, flare;
  double dir_y, dir_z;
  bool airfoil;
};

// clang-format off
// Dorsal fin over 0.45-0.65 L, 0.09 L high (LEAP's design ranges: 0.45-0.65 L, 0.08-0.1 L), its
// highest point at 3/4 of its root so that it sweeps back (falcate, Weber et al. 2009); plateau and
// flare (LEAP's choice) give at 3 m 1.1 cm at its tip and 9 cm at the thickest of its root.
constexpr Fin kDorsal{.start = 0.45, .peak = 0.60, .end = 0.65, .height = 0.09,
                      .angle = M_PI, .plateau = 0.06, .flare = 0.14,
                      .dir_y = 1.0, .dir_z = 0.0, .airfoil = true};
// Flippers over 0.2-0.3 L, reaching 0.135 L from the body, 35 degrees below the horizontal (the
// issue's ranges: 0.12-0.15 L, 30-40 degrees), swept back like the dorsal fin; the +z one,
// mirrored.
constexpr double kFlipperDown = 35.0 * M_PI / 180.0;
const Fin kFlipper{.start = 0.20, .peak = 0.27, .end = 0.30, .height = 0.135,
                   .angle = M_PI / 2 - kFlipperDown, .plateau = 0.06, .flare = 0.10,
                   .dir_y = -std::sin(kFlipperDown), .dir_z = std::cos(kFlipperDown), .airfoil = true};
// Flukes: the +z one (mirrored) from 0.87 L, the span growing (sin^2) to the notch, where the tips
// are 0.125 L from the axis (span 0.25 L; Fish 1998: 0.2-0.3 L); the height is set in make_dolphin
// as that less the notch's half-width. A wide flare makes them taper from the tail stock to a thin
// tip, 0.3 of the local section height; the root chord gives an aspect ratio of 3.6 (LEAP's choice;
// Fish 1998: 3-4). Their thickness follows the tail's sections, thinning to the notch.
constexpr double kFlukeSemiSpan = 0.125;
constexpr Fin kFluke{.start = 0.87, .peak = 1.0, .end = 1.0, .height = 0.0,
                     .angle = M_PI / 2, .plateau = 0.30, .flare = 0.70,
                     .dir_y = 0.0, .dir_z = 1.0, .airfoil = false};
// clang-format on

double fin_profile(const Fin& f, double s) {
  if (s <= f.start || s > f.end) return 0.0;
  if (s <= f.peak) {
    const double rise = std::sin(0.5 * M_PI * (s - f.start) / (f.peak - f.start));
    return f.height * rise * rise;
  }
  const double fall = (f.end - s) / (f.end - f.peak);
  return f.height * fall * fall;
}

// The NACA 4-digit thickness form at x in [0, 1] of the chord (Abbott & von Doenhoff 1959, Theory
// of Wing Sections, sec. 6.4), divided by its maximum (at x = 0.3).
double naca_thickness(double x) {
  const auto form = [](double u) {
    return 0.2969 * std::sqrt(u) - 0.1260 * u - 0.3516 * u * u + 0.2843 * u * u * u -
           0.1015 * u * u * u * u;
  };
  return form(x) / form(0.3);
}

double fin_weight(const Fin& f, double s, double t) {
  const double scale = f.airfoil ? naca_thickness((s - f.start) / (f.end - f.start)) : 1.0;
  const double plateau = f.plateau * scale, flare = f.flare * scale;
  const double off = std::abs(t - f.angle);
  if (off <= plateau) return 1.0;
  if (off >= plateau + flare) return 0.0;
  const double u = (plateau + flare - off) / flare;
  return u * u * u * (10 - 15 * u + 6 * u * u);  // smootherstep: C2 at both ends of the flare
}

// Monotone piecewise cubic Hermite interpolation (Fritsch & Carlson 1980, SIAM J Numer Anal
// 17:238): interior slopes the weighted harmonic mean of the neighbouring secants (Fritsch &
// Butland 1984, SIAM J Sci Stat Comput 5:300), zero where they change sign; end slopes by the
// shape-preserving three-point formula (Moler, Numerical Computing with MATLAB, 2004, ch. 3). No
// overshoot between knots.
class MonotoneCubic {
 public:
  MonotoneCubic(std::vector<double> x, std::vector<double> y)
      : x_(std::move(x)), y_(std::move(y)), d_(x_.size()) {
    const std::size_t n = x_.size();
    std::vector<double> h(n - 1), del(n - 1);
    for (std::size_t k = 0; k + 1 < n; ++k) {
      h[k] = x_[k + 1] - x_[k];
      del[k] = (y_[k + 1] - y_[k]) / h[k];
    }
    for (std::size_t k = 1; k + 1 < n; ++k) {
      if (del[k - 1] * del[k] <= 0) continue;
      const double w1 = 2 * h[k] + h[k - 1], w2 = h[k] + 2 * h[k - 1];
      d_[k] = (w1 + w2) / (w1 / del[k - 1] + w2 / del[k]);
    }
    d_[0] = end_slope(h[0], h[1], del[0], del[1]);
    d_[n - 1] = end_slope(h[n - 2], h[n - 3], del[n - 2], del[n - 3]);
  }
  double operator()(double x) const {
    const std::size_t k = std::size_t(
        std::clamp<std::ptrdiff_t>(std::upper_bound(x_.begin(), x_.end(), x) - x_.begin() - 1, 0,
                                   std::ptrdiff_t(x_.size()) - 2));
    const double h = x_[k + 1] - x_[k], u = (x - x_[k]) / h;
    const double h00 = (1 + 2 * u) * (1 - u) * (1 - u), h10 = u * (1 - u) * (1 - u),
                 h01 = u * u * (3 - 2 * u), h11 = u * u * (u - 1);
    return h00 * y_[k] + h10 * h * d_[k] + h01 * y_[k + 1] + h11 * h * d_[k + 1];
  }

 private:
  static double end_slope(double h0, double h1, double del0, double del1) {
    const double d = ((2 * h0 + h1) * del0 - h0 * del1) / (h0 + h1);
    if (d * del0 <= 0) return 0.0;
    if (del0 * del1 <= 0 && std::abs(d) > 3 * std::abs(del0)) return 3 * del0;
    return d;
  }
  std::vector<double> x_, y_, d_;
};

// The body without fins, non-dimensional. The squared half-axes are interpolated (proportional to
// the section area): monotone between knots like the axes themselves, and growing linearly from the
// rostrum tip, which makes the tip round (radius ~ sqrt(s)) rather than a cone.
class BodyShape {
 public:
  BodyShape() : BodyShape(knots()) {}
  double half_width(double s) const { return std::sqrt(std::max(a2_(s), 0.0)); }
  double half_height(double s) const { return std::sqrt(std::max(b2_(s), 0.0)); }
  double centre_y(double s) const { return yc_(s); }

 private:
  explicit BodyShape(const std::vector<Knot>& k)
      : a2_(column(k, [](const Knot& q) { return 0.25 * q.width * q.width; })),
        b2_(column(k, [](const Knot& q) { return 0.25 * q.height * q.height; })),
        yc_(column(k, [](const Knot& q) { return q.centre_y; })) {}
  static std::vector<Knot> knots() {
    std::vector<Knot> k(std::begin(kHead), std::end(kHead));
    for (std::size_t r = 0; r < kDolphinStations.size(); ++r) {
      const DolphinStation& row = kDolphinStations[r];
      const StationChange& c = kStationChanges[r];
      k.push_back(
          {c.s, row.width_over_L * c.width_factor, row.height_over_L * c.height_factor, 0.0});
    }
    k.push_back(kNotch);
    return k;
  }
  template <class F>
  static MonotoneCubic column(const std::vector<Knot>& k, F value) {
    std::vector<double> s, v;
    for (const Knot& q : k) {
      s.push_back(q.s);
      v.push_back(value(q));
    }
    return {std::move(s), std::move(v)};
  }
  MonotoneCubic a2_, b2_, yc_;
};

// A grid on [0, span] with the point density 1 + sum_k weight_k exp(-((x - centre_k) / width_k)^2):
// x(q) is where the density's integral (in closed form, erf) reaches q of its total; found by
// bisection; x(0) = 0 and x(1) = span exactly.
struct Cluster {
  double centre, width, weight;
};
class ClusteredGrid {
 public:
  ClusteredGrid(double span, std::vector<Cluster> clusters)
      : span_(span), clusters_(std::move(clusters)) {}
  double operator()(double q) const {
    if (q <= 0) return 0.0;
    if (q >= 1) return span_;
    const double target = q * integral(span_);
    double lo = 0, hi = span_;
    constexpr int halvings = 60;  // to the last bit of a double on [0, span]
    for (int it = 0; it < halvings; ++it)
      (integral(0.5 * (lo + hi)) < target ? lo : hi) = 0.5 * (lo + hi);
    return 0.5 * (lo + hi);
  }

 private:
  double integral(double x) const {
    double sum = x;
    for (const Cluster& c : clusters_)
      sum += c.weight * c.width * std::sqrt(M_PI) / 2 *
             (std::erf((x - c.centre) / c.width) - std::erf(-c.centre / c.width));
    return sum;
  }
  double span_;
  std::vector<Cluster> clusters_;
};

// Ring stations (/ L): rings closer where the shape changes fastest along the body: the round
// rostrum tip and the beak, the steep trailing edges of the flippers and the dorsal fin, the
// flukes. Weights and widths are LEAP's choice: at 200 stations and 3 m, rings 5-6 mm apart at the
// rostrum and the flipper's trailing edge, 8-9 mm at the dorsal fin's, 9-14 mm over the flukes,
// 23 mm in the mid-body.
ClusteredGrid ring_grid() {
  return ClusteredGrid(1.0,
                       {{0.0, 0.02, 4.0},
                        {0.5 * (kFlipper.peak + kFlipper.end), kFlipper.end - kFlipper.peak, 3.0},
                        {0.5 * (kDorsal.peak + kDorsal.end), kDorsal.end - kDorsal.peak, 2.0},
                        {1.0, 0.1, 1.5}});
}

// Angles of the ring vertices on [0, pi] (the +z half; the -z half mirrors them): five times the
// density at the centre of the dorsal fin and of the flipper (weight 4 over the fin's plateau and
// flare, LEAP's choice), so that these fins (a few cm thick, 0.3-0.4 m high at 3 m) get several
// vertices across their walls.
ClusteredGrid angle_grid() {
  return ClusteredGrid(M_PI, {{kDorsal.angle, kDorsal.plateau + kDorsal.flare, 4.0},
                              {kFlipper.angle, kFlipper.plateau + kFlipper.flare, 4.0}});
}

}  // namespace

SectionedMesh make_dolphin(const DolphinOptions& o) {
  // 16: enough for the fins to be more than a spike; 10000: keeps the int indices of TriangleMesh
  // (stations x around + 2 vertices) far from overflow.
  constexpr int min_grid = 16, max_grid = 10000;
  if (!(o.length > 0) || o.stations < min_grid || o.around < min_grid || o.stations > max_grid ||
      o.around > max_grid)
    throw std::invalid_argument("make_dolphin: needs length > 0 and " + std::to_string(min_grid) +
                                " to " + std::to_string(max_grid) +
                                " stations and vertices around, got length " +
                                std::to_string(o.length) + ", " + std::to_string(o.stations) +
                                " stations, " + std::to_string(o.around) + " around");
  const double L = o.length;
  const int N = o.stations, M = o.around;
  const BodyShape body;
  Fin fluke = kFluke;
  fluke.height = kFlukeSemiSpan - body.half_width(1.0);
  const Fin* fins[] = {&kDorsal, &kFlipper, &fluke};
  const ClusteredGrid rings = ring_grid(), angles = angle_grid();
  std::vector<double> half_ring;  // the angles of columns 0..M/2, the same in every ring
  for (int j = 0; 2 * j <= M; ++j) half_ring.push_back(angles(2.0 * j / M));

  SectionedMesh d;
  d.length = L;
  auto add_vertex = [&](const Vec3& p, int row, int column) {
    d.mesh.vertices.push_back(p);
    d.station.push_back(p.x());
    d.row.push_back(row);
    d.column.push_back(column);
  };
  add_vertex(Vec3(0, body.centre_y(0) * L, 0), 0, -1);
  d.sections.push_back({0, body.centre_y(0) * L, 0, 0});
  for (int i = 1; i <= N; ++i) {
    const double s = rings(double(i) / N), a = body.half_width(s), b = body.half_height(s),
                 yc = body.centre_y(s);
    const double x = s * L;
    d.sections.push_back({x, yc * L, 2 * a * L, 2 * b * L});
    const std::size_t first = d.mesh.vertices.size();
    for (int j = 0; j < M; ++j) {
      if (2 * j > M) {  // the -z half: the mirror image of column M - j
        const Vec3& m = d.mesh.vertices[first + std::size_t(M - j)];
        add_vertex(Vec3(x, m.y(), -m.z()), i, j);
        continue;
      }
      const double t = half_ring[std::size_t(j)];
      // On the symmetry plane (the belly and the back) z is exactly 0.
      double z = (j == 0 || 2 * j == M) ? 0.0 : a * std::sin(t), y = yc - b * std::cos(t);
      for (const Fin* f : fins) {
        const double h = fin_profile(*f, s);
        if (h == 0) continue;
        const double push = h * fin_weight(*f, s, t);
        y += push * f->dir_y;
        z += push * f->dir_z;
      }
      add_vertex(Vec3(x, y * L, z * L), i, j);
    }
  }
  add_vertex(Vec3(L, body.centre_y(1.0) * L, 0), N, -1);
  const int cap = int(d.mesh.vertices.size()) - 1;

  // Outward: t runs from the belly through +z to the back, clockwise seen from the tail (+x).
  const auto ring = [&](int i, int j) { return 1 + (i - 1) * M + j % M; };
  auto& faces = d.mesh.faces;
  for (int j = 0; j < M; ++j) faces.push_back({0, ring(1, j), ring(1, j + 1)});
  for (int i = 1; i < N; ++i)
    for (int j = 0; j < M; ++j) {
      faces.push_back({ring(i, j), ring(i + 1, j), ring(i + 1, j + 1)});
      faces.push_back({ring(i, j), ring(i + 1, j + 1), ring(i, j + 1)});
    }
  // The notch cap, a flat fan: the last ring is star-shaped about its centre (the flukes push it
  // out along z only, away from the centre).
  for (int j = 0; j < M; ++j) faces.push_back({cap, ring(N, j + 1), ring(N, j)});
  return d;
}

DolphinMeasures measure_dolphin(const SectionedMesh& d) {
  const double L = d.length;
  DolphinMeasures r;
  r.volume = mesh_mass_properties(d.mesh).volume;
  double diameter = 0;
  r.tail_stock_ratio = 1e300;
  for (const BodySection& sec : d.sections) {
    const double size = std::max(sec.width, sec.height);
    if (size > diameter) {
      diameter = size;
      r.thickest_station = sec.station;
    }
    if (kDolphinTailStock.contains(sec.station / L))
      r.tail_stock_ratio = std::min(r.tail_stock_ratio, sec.height / sec.width);
  }
  r.fineness = L / diameter;

  // Per row: the extent along z, the highest point, the farthest point along the flipper's
  // direction.
  const std::size_t rows = d.sections.size();
  std::vector<double> z_lo(rows, 0), z_hi(rows, 0), y_hi(rows, -1e300), reach(rows, -1e300);
  for (std::size_t v = 0; v < d.mesh.vertices.size(); ++v) {
    const Vec3& p = d.mesh.vertices[v];
    const auto i = std::size_t(d.row[v]);
    const BodySection& sec = d.sections[i];
    z_lo[i] = std::min(z_lo[i], p.z());
    z_hi[i] = std::max(z_hi[i], p.z());
    y_hi[i] = std::max(y_hi[i], p.y());
    // Beyond the ellipse's support line along the flipper's direction.
    const double support =
        std::hypot(0.5 * sec.width * kFlipper.dir_z, 0.5 * sec.height * kFlipper.dir_y);
    reach[i] = std::max(reach[i],
                        (p.y() - sec.centre_y) * kFlipper.dir_y + p.z() * kFlipper.dir_z - support);
  }
  double area = 0;
  for (std::size_t i = 1; i < rows; ++i) {
    const double s = d.sections[i].station / L;
    if (s >= kDorsal.start && s <= kDorsal.end)
      r.dorsal_fin_height = std::max(r.dorsal_fin_height,
                                     y_hi[i] - d.sections[i].centre_y - 0.5 * d.sections[i].height);
    if (s >= kFlipper.start && s <= kFlipper.end)
      r.flipper_reach = std::max(r.flipper_reach, reach[i]);
    if (s < kFluke.start) continue;
    r.fluke_span = std::max(r.fluke_span, z_hi[i] - z_lo[i]);
    if (d.sections[i - 1].station / L >= kFluke.start)
      area += 0.5 * (z_hi[i] - z_lo[i] + z_hi[i - 1] - z_lo[i - 1]) *
              (d.sections[i].station - d.sections[i - 1].station);
  }
  r.fluke_aspect_ratio = r.fluke_span * r.fluke_span / area;

  // Fluke thickness at half the semi-span: the ring edges that cross z = span / 4.
  const double zq = 0.25 * r.fluke_span;
  std::vector<double> cross_lo(rows, 1e300), cross_hi(rows, -1e300);
  const auto& vs = d.mesh.vertices;
  for (const auto& f : d.mesh.faces)
    for (int k = 0; k < 3; ++k) {
      const auto a = std::size_t(f[std::size_t(k)]), b = std::size_t(f[std::size_t((k + 1) % 3)]);
      if (d.row[a] != d.row[b] || d.column[a] < 0 || d.column[b] < 0) continue;  // not a ring edge
      const double za = vs[a].z(), zb = vs[b].z();
      if ((za - zq) * (zb - zq) > 0 || za == zb) continue;
      const double y = vs[a].y() + (zq - za) / (zb - za) * (vs[b].y() - vs[a].y());
      const auto i = std::size_t(d.row[a]);
      cross_lo[i] = std::min(cross_lo[i], y);
      cross_hi[i] = std::max(cross_hi[i], y);
    }
  for (std::size_t i = 1; i < rows; ++i)
    if (d.sections[i].station / L >= kFluke.start && cross_hi[i] > cross_lo[i])
      r.fluke_thickness = std::max(r.fluke_thickness, cross_hi[i] - cross_lo[i]);
  return r;
}

}  // namespace leap::body
