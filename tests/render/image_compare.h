#pragma once
// Comparing two renderings the way the golden-image tests do, through OpenCV: PSNR (cv::PSNR) and
// SSIM by the standard Gaussian-window formula (Wang, Bovik, Sheikh and Simoncelli 2004: an 11 x 11
// window of sigma 1.5, K1 = 0.01, K2 = 0.03, L = 255), over the R, G and B channels (alpha is not
// compared: the renderer's PNGs are opaque). Also the picture of where two images differ that a
// failing golden test leaves behind.

#include "zmpkit/render/image.h"

namespace zmpkit::testing {

/// cv::PSNR over R, G and B [dB]; NaN when the sizes differ. OpenCV gives about 361 dB, not +inf,
/// for identical images (it adds DBL_EPSILON to the RMS difference).
double PsnrCv(const render::Image& a, const render::Image& b);

/// The mean SSIM over every pixel and the three colour channels, 1 for identical images; NaN when
/// the sizes differ or an image is smaller than the window. Borders are reflected (OpenCV's
/// BORDER_REFLECT_101), so edge pixels have a full window too.
double Ssim(const render::Image& a, const render::Image& b);

/// Where `actual` differs from `expected`: `expected` faded to a light grey, with every differing
/// pixel painted red, darker the larger its largest channel difference (full red from 64 levels on).
/// Empty when the sizes differ.
render::Image DifferenceImage(const render::Image& expected, const render::Image& actual);

}  // namespace zmpkit::testing
