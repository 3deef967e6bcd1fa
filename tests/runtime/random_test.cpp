// The run's generator: its Gaussian draw (the ziggurat) against the standard normal's
// moments, tails and distribution function, the independence of consecutive draws, and the
// reproducibility of a stream.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "somod/runtime/random.h"

namespace somod::runtime {
namespace {

std::vector<double> normals(std::uint64_t seed, int n) {
  Rng rng(seed);
  std::vector<double> out(static_cast<std::size_t>(n));
  for (double& v : out) v = rng.normal();
  return out;
}

double normalCdf(double x) {
  return 0.5 * std::erfc(-x / std::sqrt(2.0));
}

TEST(Random, TheNormalDrawIsAStandardGaussian) {
  const int n = 1000000;
  std::vector<double> v = normals(42, n);
  double mean = 0;
  for (double x : v) mean += x;
  mean /= n;
  double m2 = 0, m3 = 0, m4 = 0;
  for (double x : v) {
    const double d = x - mean;
    m2 += d * d;
    m3 += d * d * d;
    m4 += d * d * d * d;
  }
  m2 /= n;
  m3 /= n;
  m4 /= n;
  // Bounds of about four standard errors for a million draws.
  EXPECT_NEAR(mean, 0.0, 0.004);
  EXPECT_NEAR(m2, 1.0, 0.006);
  EXPECT_NEAR(m3 / std::pow(m2, 1.5), 0.0, 0.01) << "skewness";
  EXPECT_NEAR(m4 / (m2 * m2) - 3.0, 0.0, 0.02) << "excess kurtosis";
  // Two-sided tail shares, the last beyond the ziggurat's base layer (drawn by its own path).
  for (const double t : {1.0, 2.0, 3.0, 3.442619855899, 4.0}) {
    const double expected = 2.0 * (1.0 - normalCdf(t));
    const auto beyond =
        std::count_if(v.begin(), v.end(), [t](double x) { return std::abs(x) > t; });
    const double share = static_cast<double>(beyond) / n;
    EXPECT_NEAR(share, expected, 4.0 * std::sqrt(expected / n) + 1e-6) << "beyond " << t;
  }
  // Kolmogorov–Smirnov against the normal distribution function: the critical distance at
  // a 0.1% level is 1.95 / sqrt(n).
  std::sort(v.begin(), v.end());
  double distance = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const double f = normalCdf(v[i]);
    distance = std::max({distance, std::abs(f - static_cast<double>(i) / n),
                         std::abs(f - static_cast<double>(i + 1) / n)});
  }
  EXPECT_LT(distance, 1.95 / std::sqrt(static_cast<double>(n)));
}

TEST(Random, ConsecutiveNormalsAreUncorrelated) {
  const int n = 400000;
  const std::vector<double> v = normals(7, n);
  double plain = 0, squares = 0, sizes = 0;  // lag-1 products of values, squares, magnitudes
  for (int i = 1; i < n; ++i) {
    const double a = v[static_cast<std::size_t>(i - 1)], b = v[static_cast<std::size_t>(i)];
    plain += a * b;
    squares += (a * a - 1.0) * (b * b - 1.0);
    sizes += (std::abs(a) - std::sqrt(2.0 / M_PI)) * (std::abs(b) - std::sqrt(2.0 / M_PI));
  }
  // Each correlation's standard error is about 1 / sqrt(n) = 0.0016.
  EXPECT_NEAR(plain / n, 0.0, 0.007);
  EXPECT_NEAR(squares / n / 2.0, 0.0, 0.007);  // var(x^2 - 1) = 2
  EXPECT_NEAR(sizes / n / (1.0 - 2.0 / M_PI), 0.0, 0.007);
}

TEST(Random, AStreamIsTheSameEveryTimeAndStreamsDiffer) {
  Rng a = Rng::stream(1, 10, 3), b = Rng::stream(1, 10, 3), c = Rng::stream(1, 11, 3),
      d = Rng::stream(1, 10, 4);
  int sameC = 0, sameD = 0;
  for (int i = 0; i < 1000; ++i) {
    const double x = a.normal();
    ASSERT_EQ(x, b.normal()) << "draw " << i;
    sameC += x == c.normal() ? 1 : 0;
    sameD += x == d.normal() ? 1 : 0;
  }
  EXPECT_EQ(sameC, 0) << "another tick";
  EXPECT_EQ(sameD, 0) << "another agent";
}

}  // namespace
}  // namespace somod::runtime
