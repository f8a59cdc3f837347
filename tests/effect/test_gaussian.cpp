// Gaussian kernels: normalisation, shape, radius rule and the degenerate sigmas.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>

#include "engine/effect/gaussian.h"

using fx::effect::gaussianWeights;
using fx::effect::kMaxGaussianRadius;

namespace {

// w[0] + 2 * sum(w[1..r]): the kernel's total weight, counting both sides.
double total(const std::vector<double>& w) {
  double s = w[0];
  for (size_t k = 1; k < w.size(); ++k) s += 2.0 * w[k];
  return s;
}

}  // namespace

TEST_CASE("gaussian: weights sum to 1 within 1e-12 for every sigma") {
  for (double sigma :
       {0.002, 0.1, 0.3, 0.5, 1.0, 1.5, 2.0, 3.3, 7.0, 12.5, 20.0, 21.0, 30.0, 100.0}) {
    CAPTURE(sigma);
    const auto w = gaussianWeights(sigma);
    CHECK(std::abs(total(w) - 1.0) < 1e-12);
  }
}

TEST_CASE("gaussian: radius is ceil(3 sigma), capped at 63") {
  CHECK(gaussianWeights(0.002).size() == 2);  // ceil(0.006) = 1
  CHECK(gaussianWeights(0.5).size() == 3);    // ceil(1.5) = 2
  CHECK(gaussianWeights(1.0).size() == 4);    // exactly 3
  CHECK(gaussianWeights(1.01).size() == 5);   // ceil(3.03) = 4
  CHECK(gaussianWeights(2.0).size() == 7);
  CHECK(gaussianWeights(20.0).size() == 61);
  CHECK(gaussianWeights(21.0).size() == 64);  // 63, the cap exactly
  CHECK(gaussianWeights(22.0).size() == size_t(kMaxGaussianRadius) + 1);
  CHECK(gaussianWeights(1e6).size() == size_t(kMaxGaussianRadius) + 1);
}

TEST_CASE("gaussian: a sigma too large for an int still gives the capped kernel") {
  // ceil(3 sigma) does not fit in an int; the cap must apply before any conversion.
  const auto w = gaussianWeights(1e10);
  REQUIRE(w.size() == size_t(kMaxGaussianRadius) + 1);
  CHECK(std::abs(total(w) - 1.0) < 1e-12);
  CHECK(gaussianWeights(std::numeric_limits<double>::max()).size() == 64);
}

TEST_CASE("gaussian: the shape is exp(-k^2 / (2 sigma^2)), decreasing from the centre") {
  const double sigma = 2.5;
  const auto w = gaussianWeights(sigma);
  for (size_t k = 1; k < w.size(); ++k) {
    CAPTURE(k);
    CHECK(w[k] < w[k - 1]);
    const double expected = std::exp(-0.5 * double(k * k) / (sigma * sigma));
    CHECK(std::abs(w[k] / w[0] - expected) < 1e-14);
  }
}

TEST_CASE("gaussian: sigma -> 0, negative, NaN and Inf give the identity") {
  for (double sigma :
       {0.0, 1e-4, 1e-3, -1.0, std::numeric_limits<double>::quiet_NaN(),
        std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()}) {
    CAPTURE(sigma);
    CHECK(gaussianWeights(sigma) == std::vector<double>{1.0});
  }
  // Just above the cut the side weight is exp(-0.5 / sigma^2): 0 in double precision.
  const auto w = gaussianWeights(0.0011);
  REQUIRE(w.size() == 2);
  CHECK(w[0] == 1.0);
  CHECK(w[1] == 0.0);
}

TEST_CASE("gaussian: one-sided storage is symmetric by construction") {
  // The GLSL side reads w[abs(k)]; a full kernel built from it is symmetric and sums to 1.
  const auto w = gaussianWeights(4.0);
  const int r = int(w.size()) - 1;
  std::vector<double> full;
  for (int k = -r; k <= r; ++k) full.push_back(w[size_t(std::abs(k))]);
  double sum = 0;
  for (size_t k = 0; k < full.size(); ++k) {
    CHECK(full[k] == full[full.size() - 1 - k]);
    sum += full[k];
  }
  CHECK(std::abs(sum - 1.0) < 1e-12);
}
