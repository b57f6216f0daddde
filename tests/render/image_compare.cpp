#include "render/image_compare.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace zmpkit::testing {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kWindow = 11;
constexpr double kSigma = 1.5;

bool SameSize(const render::Image& a, const render::Image& b) {
  return a.width == b.width && a.height == b.height && a.rgba.size() == b.rgba.size() &&
         a.rgba.size() == static_cast<std::size_t>(a.width) * static_cast<std::size_t>(a.height) * 4;
}

// The R, G and B channels as a 3-channel 8-bit matrix (a copy: cv::Mat may not alias a const vector).
cv::Mat Rgb(const render::Image& image) {
  const cv::Mat rgba(image.height, image.width, CV_8UC4, const_cast<std::uint8_t*>(image.rgba.data()));
  cv::Mat rgb;
  cv::cvtColor(rgba, rgb, cv::COLOR_RGBA2RGB);
  return rgb;
}

// The mean of the SSIM map of two 8-bit single-channel planes.
double SsimOfPlane(const cv::Mat& plane_a, const cv::Mat& plane_b) {
  const double c1 = (0.01 * 255.0) * (0.01 * 255.0);
  const double c2 = (0.03 * 255.0) * (0.03 * 255.0);
  cv::Mat x, y;
  plane_a.convertTo(x, CV_64F);
  plane_b.convertTo(y, CV_64F);
  const auto blur = [](const cv::Mat& m) {
    cv::Mat out;
    cv::GaussianBlur(m, out, cv::Size(kWindow, kWindow), kSigma, kSigma, cv::BORDER_REFLECT_101);
    return out;
  };
  const cv::Mat mu_x = blur(x), mu_y = blur(y);
  const cv::Mat mu_xx = mu_x.mul(mu_x), mu_yy = mu_y.mul(mu_y), mu_xy = mu_x.mul(mu_y);
  const cv::Mat var_x = blur(x.mul(x)) - mu_xx;
  const cv::Mat var_y = blur(y.mul(y)) - mu_yy;
  const cv::Mat cov_xy = blur(x.mul(y)) - mu_xy;
  const cv::Mat numerator = (2.0 * mu_xy + c1).mul(2.0 * cov_xy + c2);
  const cv::Mat denominator = (mu_xx + mu_yy + c1).mul(var_x + var_y + c2);
  cv::Mat map;
  cv::divide(numerator, denominator, map);
  return cv::mean(map)[0];
}

}  // namespace

double PsnrCv(const render::Image& a, const render::Image& b) {
  if (!SameSize(a, b)) return kNaN;
  if (a.rgba.empty()) return std::numeric_limits<double>::infinity();
  return cv::PSNR(Rgb(a), Rgb(b), 255.0);
}

double Ssim(const render::Image& a, const render::Image& b) {
  if (!SameSize(a, b) || a.width < kWindow || a.height < kWindow) return kNaN;
  // Channel by channel (OpenCV's matrix expressions on several channels at once are deprecated).
  std::vector<cv::Mat> xs, ys;
  cv::split(Rgb(a), xs);
  cv::split(Rgb(b), ys);
  double sum = 0.0;
  for (std::size_t c = 0; c < 3; ++c) sum += SsimOfPlane(xs[c], ys[c]);
  return sum / 3.0;
}

render::Image DifferenceImage(const render::Image& expected, const render::Image& actual) {
  if (!SameSize(expected, actual)) return {};
  render::Image out{expected.width, expected.height, std::vector<std::uint8_t>(expected.rgba.size())};
  for (std::size_t i = 0; i + 4 <= expected.rgba.size(); i += 4) {
    int largest = 0;
    int grey = 0;
    for (std::size_t c = 0; c < 3; ++c) {
      largest = std::max(largest, std::abs(int{expected.rgba[i + c]} - int{actual.rgba[i + c]}));
      grey += expected.rgba[i + c];
    }
    const auto faded = static_cast<std::uint8_t>(192 + grey / 3 / 4);  // 192..255: the figure, faintly
    if (largest == 0) {
      out.rgba[i] = out.rgba[i + 1] = out.rgba[i + 2] = faded;
    } else {
      const int strength = std::min(255, 128 + 2 * largest);  // visible even for one level
      out.rgba[i] = 255;
      out.rgba[i + 1] = out.rgba[i + 2] = static_cast<std::uint8_t>(255 - strength);
    }
    out.rgba[i + 3] = 255;
  }
  return out;
}

}  // namespace zmpkit::testing
