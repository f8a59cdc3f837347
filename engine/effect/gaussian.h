// Gaussian kernels computed on the CPU from sigma, for separable blurs.
#pragma once

#include <vector>

namespace fx::effect {

// The largest radius a kernel may have; the GLSL array holds kMaxGaussianRadius + 1 weights.
inline constexpr int kMaxGaussianRadius = 63;

// Weights w[0..r] of a discrete Gaussian of standard deviation `sigma` in pixels, with
// r = ceil(3 sigma) capped at kMaxGaussianRadius, normalised so w[0] + 2 * sum(w[1..r]) = 1.
// sigma <= 1e-3 (or not finite) gives the identity {1}.
[[nodiscard]] std::vector<double> gaussianWeights(double sigma);

}  // namespace fx::effect
