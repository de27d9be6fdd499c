#include "midline.hpp"

#include <algorithm>
#include <stdexcept>

namespace leap::body {

namespace {

// Gauss-Legendre on [0, 1], 5 nodes (Abramowitz & Stegun 25.4.30, mapped from [-1, 1]).
constexpr std::array<double, 5> kNode = {0.04691007703066800, 0.23076534494715845, 0.5, 0.76923465505284155,
                                         0.95308992296933200};
constexpr std::array<double, 5> kWeight = {0.11846344252809454, 0.23931433524968324, 0.28444444444444444,
                                           0.23931433524968324, 0.11846344252809454};

}  // namespace

Midline::Midline(double length, int segments) : length_(length) {
  if (!(length > 0) || segments < 1) throw std::invalid_argument("Midline: length > 0 and at least one segment");
  theta_.assign(std::size_t(segments) + 1, 0.0);
  r_.assign(std::size_t(segments) + 1, Eigen::Vector2d::Zero());
  kappa_ = [](double) { return 0.0; };
  integrate(kappa_);
}

double Midline::turn(double s0, double h) const {
  double sum = 0;
  for (int j = 0; j < 5; ++j) sum += kWeight[std::size_t(j)] * kappa_(s0 + kNode[std::size_t(j)] * h);
  return sum * h;
}

Eigen::Vector2d Midline::advance(double s0, double theta0, double h) const {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (int j = 0; j < 5; ++j) {
    const double hj = kNode[std::size_t(j)] * h;
    const double th = theta0 + turn(s0, hj);
    sum += kWeight[std::size_t(j)] * Eigen::Vector2d(std::cos(th), std::sin(th));
  }
  return sum * h;
}

void Midline::integrate(const Curvature& kappa) {
  kappa_ = kappa;
  const int n = segments();
  const double h = length_ / n;
  theta_[0] = 0;
  r_[0].setZero();
  for (int i = 0; i < n; ++i) {
    const double s0 = station(i);
    r_[std::size_t(i) + 1] = r_[std::size_t(i)] + advance(s0, theta_[std::size_t(i)], h);
    theta_[std::size_t(i) + 1] = theta_[std::size_t(i)] + turn(s0, h);
  }
}

double Midline::angle_at(double s) const {
  const int n = segments();
  const int i = std::clamp(int(std::floor(s / length_ * n)), 0, n - 1);
  return theta_[std::size_t(i)] + turn(station(i), s - station(i));
}

Eigen::Vector2d Midline::point_at(double s) const {
  const int n = segments();
  const int i = std::clamp(int(std::floor(s / length_ * n)), 0, n - 1);
  return r_[std::size_t(i)] + advance(station(i), theta_[std::size_t(i)], s - station(i));
}

}  // namespace leap::body
