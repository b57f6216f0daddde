#include "io/assemble.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "zmpkit/core/frames.h"

namespace zmpkit::io {

const char* ToString(Interpolation how) {
  switch (how) {
    case Interpolation::kLinear: return "linear";
    case Interpolation::kHold: return "hold";
    case Interpolation::kAngle: return "angle";
    case Interpolation::kQuaternion: return "slerp";
  }
  return "linear";
}

Interpolation DefaultInterpolation(Role role) {
  switch (role) {
    case Role::kPlannedContact: return Interpolation::kHold;
    case Role::kBaseRpy: return Interpolation::kAngle;
    case Role::kBaseQuaternion: return Interpolation::kQuaternion;
    default: return Interpolation::kLinear;
  }
}

double MedianStep(std::span<const double> t) {
  if (t.size() < 2) return 0.0;
  std::vector<double> steps(t.size() - 1);
  for (std::size_t i = 1; i < t.size(); ++i) steps[i - 1] = t[i] - t[i - 1];
  const auto mid = steps.begin() + static_cast<std::ptrdiff_t>(steps.size() / 2);
  std::nth_element(steps.begin(), mid, steps.end());
  return *mid;
}

Series Resample(std::span<const double> t_src, const Series& src, std::span<const double> t_dst,
                Interpolation how, double max_step, std::size_t& masked) {
  Series out(src.component_names(), t_dst.size());
  masked = 0;
  const std::size_t n = t_src.size();
  const std::size_t m = src.components();
  // Angles are unwrapped once, on a copy, so that no straight line runs across ±π; the result
  // stays unwrapped (continuous), which is what the analysis differentiates anyway.
  Eigen::MatrixXd unwrapped;
  const Eigen::MatrixXd* values = &src.values();
  if (how == Interpolation::kAngle) {
    unwrapped = src.values();
    std::vector<double> row(n);
    for (Eigen::Index c = 0; c < unwrapped.rows(); ++c) {
      for (std::size_t i = 0; i < n; ++i) row[i] = unwrapped(c, static_cast<Eigen::Index>(i));
      UnwrapAngles(row);
      for (std::size_t i = 0; i < n; ++i) unwrapped(c, static_cast<Eigen::Index>(i)) = row[i];
    }
    values = &unwrapped;
  }
  const bool slerp = how == Interpolation::kQuaternion && m == 4;
  const auto value = [values](std::size_t c, std::size_t i) {
    return (*values)(static_cast<Eigen::Index>(c), static_cast<Eigen::Index>(i));
  };
  // Stamps printed with fewer digits than the master's may differ from it by rounding only.
  constexpr double kSameStamp = 1e-9;  // [s]
  std::size_t i = 0;  // t_src[i] <= tau < t_src[i+1], advanced monotonically
  for (std::size_t k = 0; k < t_dst.size(); ++k) {
    const double tau = t_dst[k];
    if (n == 0 || tau < t_src[0] - kSameStamp || tau > t_src[n - 1] + kSameStamp) {
      ++masked;
      continue;
    }
    while (i + 1 < n && t_src[i + 1] <= tau + kSameStamp) ++i;
    if (std::abs(t_src[i] - tau) <= kSameStamp || i + 1 == n) {
      for (std::size_t c = 0; c < m; ++c) out.Set(c, k, value(c, i));
      continue;
    }
    if (t_src[i + 1] - t_src[i] > max_step) {  // inside a gap of the source
      ++masked;
      continue;
    }
    if (how == Interpolation::kHold) {
      for (std::size_t c = 0; c < m; ++c) out.Set(c, k, value(c, i));
      continue;
    }
    const double alpha = (tau - t_src[i]) / (t_src[i + 1] - t_src[i]);
    if (slerp) {
      const Eigen::Vector4d q = SlerpWxyz(values->col(static_cast<Eigen::Index>(i)),
                                          values->col(static_cast<Eigen::Index>(i + 1)), alpha);
      for (std::size_t c = 0; c < 4; ++c) out.Set(c, k, q[static_cast<Eigen::Index>(c)]);  // NaN stays NaN
      continue;
    }
    for (std::size_t c = 0; c < m; ++c) {
      out.Set(c, k, value(c, i) + alpha * (value(c, i + 1) - value(c, i)));  // NaN stays NaN
    }
  }
  return out;
}

std::optional<std::vector<double>> PlanTimeBase(std::span<const double> t, const ImportOptions& options,
                                                TimeBaseChange& change, std::string& note, std::string& error) {
  change = TimeBaseChange{};
  note.clear();
  error.clear();
  const std::size_t n = t.size();
  change.samples_logged = n;
  change.samples = n;
  std::vector<double> logged(t.begin(), t.end());
  if (n < 3) return logged;
  const double median = MedianStep(t);
  const double mean = (t[n - 1] - t[0]) / static_cast<double>(n - 1);
  change.min_step_s = change.max_step_s = t[1] - t[0];
  for (std::size_t k = 1; k < n; ++k) {
    const double step = t[k] - t[k - 1];
    change.min_step_s = std::min(change.min_step_s, step);
    change.max_step_s = std::max(change.max_step_s, step);
    // The analysis' own test (UniformStep): against the mean step.
    if (std::abs(step - mean) > kUniformStepTolerance * mean) ++change.irregular_steps;
  }
  change.median_step_s = median;
  change.rate_hz = 1.0 / mean;
  const bool asked = options.resample_hz > 0.0;
  if (change.irregular_steps == 0 && !asked) return logged;
  const std::string steps = fmt::format("{} samples at steps of {:.4g} / {:.4g} / {:.4g} ms (min / median / max; {} of "
                                        "{} off the mean by more than {} %)",
                                        n, 1e3 * change.min_step_s, 1e3 * median, 1e3 * change.max_step_s,
                                        change.irregular_steps, n - 1, 100 * kUniformStepTolerance);
  std::string why_not_shifted;
  if (!asked && options.time_jitter_tolerance_s > 0.0) {
    // The uniform grid nearest the stamps: t_k ≈ a + b k by least squares (exact sums about the
    // middle index, so a long log loses no digits).
    const double k_mid = 0.5 * static_cast<double>(n - 1);
    double t_mean = 0.0;
    for (double stamp : t) t_mean += stamp;
    t_mean /= static_cast<double>(n);
    double skt = 0.0, skk = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      const double dk = static_cast<double>(k) - k_mid;
      skt += dk * (t[k] - t_mean);
      skk += dk * dk;
    }
    const double b = skt / skk;
    std::vector<double> grid(n);
    double worst = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      grid[k] = t_mean + b * (static_cast<double>(k) - k_mid);
      worst = std::max(worst, std::abs(grid[k] - t[k]));
    }
    if (worst <= options.time_jitter_tolerance_s && b > 0.0) {
      change.method = "shifted";
      change.max_shift_s = worst;
      change.rate_hz = 1.0 / b;
      note = fmt::format("time base: {}; each stamp shifted onto a uniform {:.6g} Hz grid (by at most {:.3g} ms, "
                         "within the jitter tolerance of {:.3g} ms); no value was interpolated",
                         steps, change.rate_hz, 1e3 * worst, 1e3 * options.time_jitter_tolerance_s);
      return grid;
    }
    why_not_shifted = fmt::format("; not shifted: a stamp is {:.3g} ms off the nearest uniform grid, more than the "
                                  "jitter tolerance of {:.3g} ms",
                                  1e3 * worst, 1e3 * options.time_jitter_tolerance_s);
  }
  const double step = asked ? 1.0 / options.resample_hz : median;
  // A grid far longer than the log (a clock that jumped, a rate asked far above the log's) would be
  // mostly gap, or more memory than the machine has: refused with the numbers, never allocated.
  const double span = t[n - 1] - t[0];
  const double count_real = std::floor(span / step + 1e-9) + 1.0;
  const double expected = static_cast<double>(n) * median / step;  // the log's own samples at this step
  if (count_real > kMaxGridSamples || (count_real > kMinGridLimit && count_real > kMaxGridGrowth * expected)) {
    std::size_t jump = 1;
    for (std::size_t k = 2; k < n; ++k) {
      if (t[k] - t[k - 1] > t[jump] - t[jump - 1]) jump = k;
    }
    error = fmt::format("time base: {}; a uniform grid at {:.6g} Hz over the {:.6g} s the stamps span would hold {:.0f} "
                        "samples, {} (the largest step, {:.6g} s, follows stamp #{} of {}, t = {:.6g} s): a clock jump or a "
                        "misread stamp? Fix the stamps, or split the log there",
                        steps, 1.0 / step, span, count_real,
                        count_real > kMaxGridSamples
                            ? fmt::format("more than the {:.0f} allowed", kMaxGridSamples)
                            : fmt::format("over {:.0f} times the {:.0f} the log holds at that step", kMaxGridGrowth,
                                          expected),
                        t[jump] - t[jump - 1], jump, n, t[jump - 1]);
    return std::nullopt;
  }
  const auto count = static_cast<std::size_t>(count_real);
  // Grid stamps as t0 + k h, not summed, so that no rounding accumulates.
  std::vector<double> grid(count);
  for (std::size_t k = 0; k < count; ++k) grid[k] = t[0] + static_cast<double>(k) * step;
  const double max_step = options.gap_factor * median;
  std::size_t j = 0;
  for (double tau : grid) {
    while (j + 1 < n && t[j + 1] <= tau) ++j;
    if (j + 1 < n && t[j] < tau && t[j + 1] - t[j] > max_step) ++change.masked_in_gaps;
  }
  change.method = "resampled";
  change.samples = count;
  change.rate_hz = 1.0 / step;
  note = fmt::format("time base: {}; resampled onto a uniform {:.6g} Hz grid ({}; {} samples): angles unwrapped, "
                     "quaternions slerped, discrete values held; {} grid samples in gaps left masked{}",
                     steps, change.rate_hz, asked ? "as asked (--resample)" : "the median step", count,
                     change.masked_in_gaps, why_not_shifted);
  return grid;
}

std::string ChannelLabel(const ChannelKey& key) {
  std::string label(ToString(key.role));
  if (!key.qualifier.empty()) label += ":" + key.qualifier;
  return label;
}

std::optional<Assembled> AssembleOnMaster(std::vector<Stream>& streams, std::size_t master,
                                          const ImportOptions& options, ImportReport& report, DiagnosticSink& sink) {
  Assembled out;
  Stream& lead = streams[master];
  std::string note;
  std::string error;
  std::optional<std::vector<double>> time = PlanTimeBase(lead.t, options, report.time_base, note, error);
  if (!time) {
    sink.Error(lead.report.path, 0, 0, error);
    return std::nullopt;
  }
  out.time.t = std::move(*time);
  const bool as_logged = note.empty();
  const bool shifted = report.time_base.method == "shifted";
  // The original stamps belong to the logged instants only.
  if (as_logged) out.time.stamp_ns = lead.stamp_ns;
  if (!as_logged) report.notes.push_back(note);
  for (std::size_t s = 0; s < streams.size(); ++s) {
    Stream& stream = streams[s];
    // Same stamps as the master: copied as they are onto the master's time base (shifted with it).
    const bool same = (s == master || stream.t == lead.t) && (as_logged || shifted);
    const double max_step = options.gap_factor * MedianStep(stream.t);
    for (std::size_t c = 0; c < stream.channels.size(); ++c) {
      Channel& channel = stream.channels[c];
      if (same) {
        if (s != master || shifted) {
          report.resamplings.push_back({ChannelLabel(channel.key), stream.report.path, shifted ? "shifted" : "exact", 0});
        }
        out.channels.push_back(std::move(channel));
        continue;
      }
      const Interpolation how = stream.interpolation[c];
      std::size_t masked = 0;
      channel.series = Resample(stream.t, channel.series, out.time.t, how, max_step, masked);
      report.resamplings.push_back({ChannelLabel(channel.key), stream.report.path, ToString(how), masked});
      out.channels.push_back(std::move(channel));
    }
    report.files.push_back(std::move(stream.report));
  }
  return out;
}

Series BaseFrameToWorld(const Series& p_B, const Series& p_WB, const Series& rpy_WB) {
  Series p_W(p_B.component_names(), p_B.size());
  // A point and a pose need three components each; anything else stays missing, never guessed.
  if (p_B.components() != 3 || p_WB.components() != 3 || rpy_WB.components() != 3 || p_WB.size() != p_B.size() ||
      rpy_WB.size() != p_B.size()) {
    return p_W;
  }
  for (std::size_t k = 0; k < p_B.size(); ++k) {
    if (!p_B.sample_valid(k) || !p_WB.sample_valid(k) || !rpy_WB.sample_valid(k)) continue;
    const Eigen::Matrix3d R_WB = RpyToRotation(rpy_WB.value(0, k), rpy_WB.value(1, k), rpy_WB.value(2, k));
    const Eigen::Vector3d p = p_WB.sample(k).head<3>() + R_WB * p_B.sample(k).head<3>();
    for (std::size_t c = 0; c < 3; ++c) p_W.Set(c, k, p[static_cast<Eigen::Index>(c)]);
  }
  return p_W;
}

std::vector<std::int64_t> StampsNs(std::span<const double> t) {
  std::vector<std::int64_t> ns(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) ns[i] = std::llround(t[i] * 1e9);
  return ns;
}

}  // namespace zmpkit::io
