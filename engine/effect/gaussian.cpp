#include "engine/effect/gaussian.h"

#include <algorithm>
#include <cmath>

namespace fx::effect {

std::vector<double> gaussianWeights(double sigma) {
  // Below a thousandth of a pixel the side weights underflow to 0 anyway; stop before the
  // division by sigma^2 loses meaning.
  if (!(sigma > 1e-3) || !std::isfinite(sigma)) return {1.0};
  // Cap in double: ceil(3 sigma) of a huge sigma does not fit in an int.
  const int radius = int(std::min(double(kMaxGaussianRadius), std::ceil(3.0 * sigma)));
  std::vector<double> w(size_t(radius) + 1);
  double sum = 0.0;
  for (int k = 0; k <= radius; ++k) {
    w[size_t(k)] = std::exp(-0.5 * double(k) * double(k) / (sigma * sigma));
    sum += k == 0 ? w[0] : 2.0 * w[size_t(k)];
  }
  for (double& x : w) x /= sum;
  return w;
}

}  // namespace fx::effect
