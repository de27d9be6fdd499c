// The swimmer's midline (body/midline.hpp): the curve integrated from a curvature has that
// curvature, unit-speed tangents (inextensible: its length is L) and sections normal to it. The
// integrated curve is measured independently of the quadrature that built it: by Chebyshev
// differentiation (Trefethen 2000, Spectral Methods in MATLAB, ch. 6, cheb.m) of its angle and
// position, sampled on short panels where they are resolved to round-off.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "body/midline.hpp"

namespace lb = leap::body;

namespace {

// Chebyshev points on [a, b] (x_j = cos(j pi / n) mapped, j = 0..n) and the differentiation matrix.
struct Cheb {
  std::vector<double> s;
  std::vector<std::vector<double>> D;  // d/ds
  std::vector<double> w;               // Clenshaw-Curtis weights on [a, b] (Trefethen, clencurt.m)
  Cheb(double a, double b, int n)
      : s(std::size_t(n) + 1), D(std::size_t(n) + 1, std::vector<double>(std::size_t(n) + 1, 0.0)), w(std::size_t(n) + 1, 0.0) {
    std::vector<double> x(std::size_t(n) + 1), c(std::size_t(n) + 1);
    for (int j = 0; j <= n; ++j) {
      x[std::size_t(j)] = std::cos(M_PI * j / n);
      c[std::size_t(j)] = (j == 0 || j == n ? 2.0 : 1.0) * (j % 2 ? -1.0 : 1.0);
      s[std::size_t(j)] = a + (b - a) * (1 - x[std::size_t(j)]) / 2;  // increasing in j
    }
    const double scale = -2.0 / (b - a);  // ds = -(b - a) / 2 dx
    for (int i = 0; i <= n; ++i) {
      double diag = 0;
      for (int j = 0; j <= n; ++j) {
        if (i == j) continue;
        const double d = c[std::size_t(i)] / c[std::size_t(j)] / (x[std::size_t(i)] - x[std::size_t(j)]);
        D[std::size_t(i)][std::size_t(j)] = scale * d;
        diag -= d;
      }
      D[std::size_t(i)][std::size_t(i)] = scale * diag;
    }
    // n even: w_0 = w_n = 1 / (n^2 - 1); inside, (2 / n) (1 - sum_k cos(2 k theta_j) 2 / (4 k^2 - 1)
    // for k < n / 2, minus cos(n theta_j) / (n^2 - 1)); times (b - a) / 2.
    for (int j = 0; j <= n; ++j) {
      if (j == 0 || j == n) {
        w[std::size_t(j)] = 1.0 / (n * n - 1);
      } else {
        const double th = M_PI * j / n;
        double v = 1;
        for (int k = 1; k < n / 2; ++k) v -= 2 * std::cos(2 * k * th) / (4.0 * k * k - 1);
        v -= std::cos(n * th) / (n * n - 1.0);
        w[std::size_t(j)] = 2 * v / n;
      }
      w[std::size_t(j)] *= (b - a) / 2;
    }
  }
  template <class V>
  V derivative(const std::vector<V>& f, std::size_t i) const {
    V sum = f[0] * 0.0;
    for (std::size_t j = 0; j < f.size(); ++j) sum += D[i][j] * f[j];
    return sum;
  }
};

struct Measured {
  double curvature = 0, speed = 0, tangent = 0, normal = 0, kappa_max = 0;
  double length = 0;  // the integral of |dr/ds| (Clenshaw-Curtis on each panel)
};

// The largest errors over [0, L], panel by panel (0.1 m panels, 16 Chebyshev intervals each).
Measured measure(const lb::Midline& m, const std::function<double(double)>& kappa) {
  Measured e;
  const int panels = int(std::ceil(m.length() / 0.1));
  for (int p = 0; p < panels; ++p) {
    const Cheb ch(m.length() * p / panels, m.length() * (p + 1) / panels, 16);
    std::vector<double> th;
    std::vector<Eigen::Vector2d> r;
    // Positions relative to the panel's start: the same derivative with 30 times less round-off in
    // the differentiation (values of 0.1 m instead of 3 m).
    const Eigen::Vector2d origin = m.point_at(ch.s[0]);
    for (double s : ch.s) {
      th.push_back(m.angle_at(s));
      r.push_back(m.point_at(s) - origin);
    }
    for (std::size_t i = 0; i < ch.s.size(); ++i) {
      const double k = kappa(ch.s[i]);
      const Eigen::Vector2d dr = ch.derivative(r, i), t(std::cos(th[i]), std::sin(th[i])), n(-t.y(), t.x());
      e.kappa_max = std::max(e.kappa_max, std::abs(k));
      e.curvature = std::max(e.curvature, std::abs(ch.derivative(th, i) - k));
      e.speed = std::max(e.speed, std::abs(dr.norm() - 1));
      e.length += ch.w[i] * dr.norm();
      e.tangent = std::max(e.tangent, (dr - t).norm());
      e.normal = std::max(e.normal, std::abs(dr.dot(n)));
    }
  }
  return e;
}

// The paper's law at the dolphin's values while it swims up: L = 3 m, A = 1.5 m, f = 4 Hz, and
// LEAP's default lambda = L.
lb::WaveLaw dolphin_law() { return lb::WaveLaw{.length = 3, .amplitude = 1.5, .frequency = 4, .wavelength = 3}; }

}  // namespace

// A constant curvature gives a circular arc: r(L) = R (sin(L/R), 1 - cos(L/R)).
TEST(Midline, ConstantCurvatureIsACircularArc) {
  const double L = 3, R = 2;
  lb::Midline m(L, 60);
  m.integrate([&](double) { return 1 / R; });
  EXPECT_NEAR(m.angles().back(), L / R, 1e-14);
  EXPECT_NEAR((m.points().back() - Eigen::Vector2d(R * std::sin(L / R), R * (1 - std::cos(L / R)))).norm(), 0.0, 1e-14);
  EXPECT_NEAR((m.point_at(1.2345) - Eigen::Vector2d(R * std::sin(1.2345 / R), R * (1 - std::cos(1.2345 / R)))).norm(), 0.0, 1e-14);
}

// The paper's law at the dolphin's values (dolphin_law) over a beat,
// and with the jump's added curvature 1/R, R = 2 m (kappa = p kappa_swim + q kappa_bar, p = q = 1/2):
// the integrated midline's curvature is the imposed one to 1e-10 of its largest value, its length
// is L to 1e-12 relative, and the sections stay normal to it. Measured: curvature errors up to
// 4.7e-13 of 1 to 2.6 1/m, length errors up to 1.9e-15 relative, |dr/ds| - 1 up to 8.3e-13 (the
// differentiation's round-off), tangent and normal errors up to 8.3e-13.
TEST(Midline, IntegratedMidlineHasTheImposedCurvatureAndItsLength) {
  const lb::WaveLaw law = dolphin_law();
  EXPECT_DOUBLE_EQ(law.envelope(3.0), 0.75);  // a(L) = A / 2
  EXPECT_NEAR(law.envelope(0.0), 0.75 * (1 + 0.825 - 1.625), 1e-15);
  lb::Midline m(3.0, 200);
  for (double t : {0.0, 0.0625, 0.125, 0.1875}) {
    for (double q : {0.0, 0.5}) {
      const auto kappa = [&](double s) { return (1 - q) * law.curvature(s, t) + q * 0.5; };
      m.integrate(kappa);
      const Measured e = measure(m, kappa);
      EXPECT_LT(e.curvature, 1e-10 * e.kappa_max) << "t = " << t << ", q = " << q;
      EXPECT_LT(std::abs(e.length - 3.0) / 3.0, 1e-12) << "t = " << t;
      EXPECT_LT(e.speed, 1e-11) << "t = " << t;
      EXPECT_LT(e.tangent, 1e-10) << "t = " << t;
      EXPECT_LT(e.normal, 1e-10) << "t = " << t;
    }
  }
}

// Curvature (27) of the law against the curvature of its graph y(s), by central differences.
TEST(Midline, WaveLawCurvatureIsThatOfItsGraph) {
  const lb::WaveLaw law = dolphin_law();
  const double h = 1e-4, t = 0.1;
  for (double s = 0.1; s < 3; s += 0.37) {
    const double y0 = law.lateral(s - h, t), y1 = law.lateral(s, t), y2 = law.lateral(s + h, t);
    const double dy = (y2 - y0) / (2 * h), ddy = (y2 - 2 * y1 + y0) / (h * h);
    EXPECT_NEAR(law.curvature(s, t), ddy / std::pow(1 + dy * dy, 1.5), 1e-5) << "s = " << s;
  }
}
