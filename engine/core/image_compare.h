// How far an image is from a reference, in the metrics docs/speed-vs-error.md defines: linear
// light (max abs, RMSE, PSNR), display space (8-bit steps after the display encoding) and SSIM
// of display luma. `fxgraph frontier` reports them for every setting it times.
//
//   std::optional<fx::ImageError> e = fx::compareImages(out, ref, fx::DisplayEncoding::srgb);
//   if (e && e->maxSteps <= 1) ...  // within one 8-bit step of the reference everywhere
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "engine/core/image.h"

namespace fx {

// How linear values become what a display shows, for the display-space metrics.
enum class DisplayEncoding {
  srgb,     // clamped to [0, 1], then the sRGB OETF: scene-referred output (HDR effects)
  encoded,  // clamped to [0, 1] only: the values are display-referred already (after a tonemap)
};

struct ImageError {
  // Linear light, over the R, G and B channels of the pixels where the reference is finite.
  double maxAbs = 0;
  double rmse = 0;
  double psnr = 0;  // dB, peak max(1, largest |reference|); +inf when identical
  // Display space: both images encoded, then quantised to 8 bits.
  int maxSteps = 0;        // largest |code difference| of any channel
  double overOneStep = 0;  // share of pixels with some channel off by more than one step
  double ssim = 1;         // mean SSIM of display luma (Rec. 709 weights)
  size_t nonFinite = 0;    // pixels whose test value is NaN or Inf where the reference is not
  size_t referenceNonFinite = 0;  // pixels the reference itself has no finite value for
};

// Compares `test` against `reference`; nullopt when their sizes differ. A non-finite test value
// where the reference is finite makes maxAbs, rmse and maxSteps infinite (maxSteps 255).
[[nodiscard]] std::optional<ImageError> compareImages(const Image& test, const Image& reference,
                                                      DisplayEncoding encoding);

// SSIM of two single-channel images in [0, 1] (Wang, Bovik, Sheikh and Simoncelli 2004): an
// 11-tap Gaussian window of sigma 1.5 with mirrored edges, C1 = 0.01^2, C2 = 0.03^2, averaged
// over the pixels at least 5 from the border (all pixels when the image is smaller). Exposed for
// tests.
[[nodiscard]] double ssim(const std::vector<double>& a, const std::vector<double>& b, int width,
                          int height);

}  // namespace fx
