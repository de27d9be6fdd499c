#pragma once
// The swimmer's midline (DESIGN 4; the paper's eqs. (26)-(28)): an inextensible curve of length L
// in its bending plane, given by its curvature kappa(s, t) along the arc length s from the head.
// Integrating the curvature twice,
//   theta(s) = int_0^s kappa ds',   r(s) = int_0^s (cos theta, sin theta) ds',
// gives a curve whose tangent has unit length everywhere, so its length is L whatever kappa does,
// and whose curvature is kappa (Euler-Bernoulli: the sections stay normal to it). The head sits at
// r(0) = 0 with theta(0) = 0; the rigid placement is removed afterwards (Procrustes).
// Quadrature: Gauss-Legendre with 5 nodes on each of the N equal segments, theta at a node by the
// same rule on the sub-interval from the segment's start: exact for polynomial kappa of degree 9
// per segment, so for the smooth laws here the curve is the exact integral to round-off.
#include <array>
#include <cmath>
#include <functional>
#include <vector>

#include <Eigen/Dense>

namespace leap::body {

// The paper's law (26)-(27): y(s, t) = a(s) sin(k s - omega t) on the body of length L, with the
// envelope a(s) = A/2 (c0 + c1 (x - 1) + c2 (x^2 - 1)), x = s / L (c0 = 1, c1 = -0.825,
// c2 = 1.625), so a(L) = A/2; k = 2 pi / lambda, omega = 2 pi f. Its curvature is (27),
// kappa = y'' / (1 + y'^2)^(3/2). The paper gives no wavelength: LEAP's default is lambda = L.
struct WaveLaw {
  double length = 1;      // L, m
  double amplitude = 0;   // A, m
  double frequency = 0;   // f, Hz
  double wavelength = 1;  // lambda, m
  double c0 = 1, c1 = -0.825, c2 = 1.625;

  double envelope(double s) const {
    const double x = s / length;
    return 0.5 * amplitude * (c0 + c1 * (x - 1) + c2 * (x * x - 1));
  }
  double lateral(double s, double t) const { return envelope(s) * std::sin(phase(s, t)); }
  double curvature(double s, double t) const { return curvature_at(s, 2 * M_PI * frequency * t); }
  // The same with the temporal phase omega t given as wt (a schedule integrates a changing frequency).
  double curvature_at(double s, double wt) const {
    const double x = s / length, k = 2 * M_PI / wavelength, ph = k * s - wt;
    const double a = envelope(s), da = 0.5 * amplitude * (c1 + 2 * c2 * x) / length, dda = amplitude * c2 / (length * length);
    const double dy = da * std::sin(ph) + a * k * std::cos(ph);
    const double ddy = dda * std::sin(ph) + 2 * da * k * std::cos(ph) - a * k * k * std::sin(ph);
    return ddy / std::pow(1 + dy * dy, 1.5);
  }

 private:
  double phase(double s, double t) const { return 2 * M_PI * (s / wavelength - frequency * t); }
};

class Midline {
 public:
  using Curvature = std::function<double(double)>;  // kappa(s), 1/m

  // N equal segments (stations s_i = i L / N, i = 0..N).
  Midline(double length, int segments);

  // Integrates the curvature: the tangent angle and the position at every station.
  void integrate(const Curvature& kappa);
  // The tangent angle and the position at any s in [0, L] of the last integrated curvature (from
  // the station below s, by the same quadrature).
  double angle_at(double s) const;
  Eigen::Vector2d point_at(double s) const;

  double length() const { return length_; }
  int segments() const { return int(theta_.size()) - 1; }
  double station(int i) const { return length_ * i / segments(); }
  const std::vector<double>& angles() const { return theta_; }
  const std::vector<Eigen::Vector2d>& points() const { return r_; }

 private:
  // theta and r from s0 (with theta0, r0 there) to s0 + h.
  double turn(double s0, double h) const;
  Eigen::Vector2d advance(double s0, double theta0, double h) const;

  double length_;
  Curvature kappa_;
  std::vector<double> theta_;
  std::vector<Eigen::Vector2d> r_;
};

}  // namespace leap::body
