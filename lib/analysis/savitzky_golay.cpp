#include "zmpkit/analysis/filters.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include <Eigen/QR>
#include <fmt/format.h>

#include "analysis/vector_clones.h"
#include "zmpkit/core/assert.h"

namespace zmpkit {
namespace {

// What CheckSavitzkyGolay reports for enabled options; SavitzkyGolayWindowSamples demands it.
std::string SavitzkyGolayProblem(const SavitzkyGolayOptions& options, double dt, int highest_derivative) {
  if (!(std::isfinite(dt) && dt > 0.0)) {
    return fmt::format("sample step {} s is out of range: allowed a positive finite step", dt);
  }
  if (options.order < 0 || options.order > kMaxSavitzkyGolayOrder) {
    return fmt::format("Savitzky-Golay order {} is out of range: allowed {} to {}", options.order,
                       highest_derivative, kMaxSavitzkyGolayOrder);
  }
  if (options.order < highest_derivative) {
    return fmt::format("Savitzky-Golay order {} is too low: derivative {} needs order {} to {}", options.order,
                       highest_derivative, highest_derivative, kMaxSavitzkyGolayOrder);
  }
  const double samples = options.window_s / dt;
  if (!(std::isfinite(options.window_s) && options.window_s > 0.0 && samples < kMaxSavitzkyGolayWindow + 0.5)) {
    return fmt::format(
        "Savitzky-Golay window {} s is out of range: allowed above 0 s and at most {} samples ({} s at step {} s)",
        options.window_s, kMaxSavitzkyGolayWindow, kMaxSavitzkyGolayWindow * dt, dt);
  }
  return {};
}

double Factorial(int n) {
  double product = 1.0;
  for (int k = 2; k <= n; ++k) product *= k;
  return product;
}

// The derivative-th derivative at u of the polynomial sum_c coefficients[c] u^c (Horner).
double PolynomialDerivative(const Eigen::VectorXd& coefficients, int derivative, double u) {
  double value = 0.0;
  for (int c = static_cast<int>(coefficients.size()) - 1; c >= derivative; --c) {
    value = value * u + coefficients[c] * Factorial(c) / Factorial(c - derivative);
  }
  return value;
}

// The interior outputs y[i] = w[0] x[i] + sum_j w[j] (x[i+j] ± x[i-j]) (- when Odd), j = 1..half,
// for every i with a full window. Sixteen outputs at a time, tap by tap, their sums held in four
// vector registers: one sum per output would be a chain of dependent adds; across a block they
// run side by side. Each output still adds its terms in the order of j.
template <bool Odd>
ZMPKIT_VECTOR_CLONES void ConvolveCentred(std::span<const double> x, std::span<const double> pair_weights,
                                          std::span<double> y) {
  const std::size_t half = pair_weights.size() - 1;
  if (x.size() < 2 * half + 1) return;
  const std::size_t end = x.size() - half;  // outputs [half, end)
  const double* const data = x.data();
  std::size_t i = half;
  for (; i + 16 <= end; i += 16) {
    // Four named sums rather than an array, which GCC keeps in memory.
    const double w0 = pair_weights[0];
    const Double4 centre_weight = {w0, w0, w0, w0};
    Double4 sum0, sum1, sum2, sum3;
    Load4(sum0, data + i);
    Load4(sum1, data + i + 4);
    Load4(sum2, data + i + 8);
    Load4(sum3, data + i + 12);
    sum0 *= centre_weight;
    sum1 *= centre_weight;
    sum2 *= centre_weight;
    sum3 *= centre_weight;
    for (std::size_t j = 1; j <= half; ++j) {
      const double wj = pair_weights[j];
      const Double4 w = {wj, wj, wj, wj};
      Double4 after0, after1, after2, after3, before0, before1, before2, before3;
      Load4(after0, data + i + j);
      Load4(after1, data + i + 4 + j);
      Load4(after2, data + i + 8 + j);
      Load4(after3, data + i + 12 + j);
      Load4(before0, data + i - j);
      Load4(before1, data + i + 4 - j);
      Load4(before2, data + i + 8 - j);
      Load4(before3, data + i + 12 - j);
      if constexpr (Odd) {
        sum0 += w * (after0 - before0);
        sum1 += w * (after1 - before1);
        sum2 += w * (after2 - before2);
        sum3 += w * (after3 - before3);
      } else {
        sum0 += w * (after0 + before0);
        sum1 += w * (after1 + before1);
        sum2 += w * (after2 + before2);
        sum3 += w * (after3 + before3);
      }
    }
    std::memcpy(y.data() + i, &sum0, sizeof sum0);
    std::memcpy(y.data() + i + 4, &sum1, sizeof sum1);
    std::memcpy(y.data() + i + 8, &sum2, sizeof sum2);
    std::memcpy(y.data() + i + 12, &sum3, sizeof sum3);
  }
  for (; i < end; ++i) {
    double sum = pair_weights[0] * data[i];
    for (std::size_t j = 1; j <= half; ++j) {
      sum += pair_weights[j] * (Odd ? data[i + j] - data[i - j] : data[i + j] + data[i - j]);
    }
    y[i] = sum;
  }
}

}  // namespace

std::string CheckSavitzkyGolay(const SavitzkyGolayOptions& options, double dt, int highest_derivative) {
  ZMPKIT_DEMAND(highest_derivative >= 0 && highest_derivative <= 2);
  if (!options.enabled) return {};
  return SavitzkyGolayProblem(options, dt, highest_derivative);
}

int SavitzkyGolayWindowSamples(const SavitzkyGolayOptions& options, double dt) {
  const std::string problem = SavitzkyGolayProblem(options, dt, 0);
  ZMPKIT_DEMAND_MSG(problem.empty(), problem);
  int window = static_cast<int>(std::lround(options.window_s / dt));
  if (window % 2 == 0) ++window;
  int smallest = options.order + 1;
  if (smallest % 2 == 0) ++smallest;
  return std::max({window, smallest, 3});
}

SavitzkyGolay::SavitzkyGolay(int window, int order) : window_(window), order_(order) {
  ZMPKIT_DEMAND(order >= 0 && window > order && window % 2 == 1);
  const int half = window / 2;
  half_window_scale_ = std::max(half, 1);
  Eigen::MatrixXd vandermonde(window, order + 1);
  for (int i = 0; i < window; ++i) {
    const double u = (i - half) / half_window_scale_;
    double power = 1.0;
    for (int c = 0; c <= order; ++c, power *= u) vandermonde(i, c) = power;
  }
  // Through QR rather than the normal equations, whose condition number is the square.
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(vandermonde);
  const Eigen::MatrixXd q = qr.householderQ() * Eigen::MatrixXd::Identity(window, order + 1);
  fit_ = qr.matrixQR().topLeftCorner(order + 1, order + 1).triangularView<Eigen::Upper>().solve(q.transpose());
}

void SavitzkyGolay::Apply(std::span<const double> x, double dt, int derivative, std::span<double> out) const {
  ZMPKIT_DEMAND(std::isfinite(dt) && dt > 0.0);
  ZMPKIT_DEMAND(derivative >= 0 && derivative <= std::min(2, order_));
  // d/dt = d/du / (half_window_scale_ * dt), u being the scaled offset the fit is made in.
  const double per_time = 1.0 / std::pow(half_window_scale_ * dt, derivative);
  // At the centre (u = 0) only the u^derivative term survives the differentiation.
  const Eigen::VectorXd centre = fit_.row(derivative).transpose() * (Factorial(derivative) * per_time);
  const auto window = static_cast<std::size_t>(window_);
  const std::size_t half = window / 2;

  // The ends have no centred window: they read the polynomial of the nearest full window.
  const auto from_fit = [&](std::span<const double> samples, std::span<double> targets, int first_offset) {
    const Eigen::VectorXd coefficients = fit_ * Eigen::Map<const Eigen::VectorXd>(samples.data(), window_);
    for (std::size_t k = 0; k < targets.size(); ++k) {
      const double u = (first_offset + static_cast<int>(k)) / half_window_scale_;
      targets[k] = PolynomialDerivative(coefficients, derivative, u) * per_time;
    }
  };

  // The centre weights of a derivative of odd order are odd in the offset, of even order even
  // (up to rounding in the fit): as pairs they halve the multiplications.
  const bool odd = derivative % 2 == 1;
  std::vector<double> pair_weights(half + 1);
  pair_weights[0] = odd ? 0.0 : centre(static_cast<Eigen::Index>(half));
  for (std::size_t j = 1; j <= half; ++j) {
    const double after = centre(static_cast<Eigen::Index>(half + j));
    const double before = centre(static_cast<Eigen::Index>(half - j));
    pair_weights[j] = 0.5 * (odd ? after - before : after + before);
  }

  ApplyPerFiniteRun(x, out, window, [&](std::span<const double> run, std::span<double> run_out) {
    if (odd) {
      ConvolveCentred<true>(run, pair_weights, run_out);
    } else {
      ConvolveCentred<false>(run, pair_weights, run_out);
    }
    from_fit(run.first(window), run_out.first(half), -static_cast<int>(half));
    from_fit(run.last(window), run_out.last(half), 1);
  });
}

}  // namespace zmpkit
