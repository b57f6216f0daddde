#include "io/assemble.h"

#include <algorithm>
#include <cmath>

#include "zmpkit/core/frames.h"

namespace zmpkit::io {

Interpolation DefaultInterpolation(Role role) {
  return role == Role::kPlannedContact ? Interpolation::kHold : Interpolation::kLinear;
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
      for (std::size_t c = 0; c < m; ++c) out.Set(c, k, src.value(c, i));
      continue;
    }
    if (t_src[i + 1] - t_src[i] > max_step) {  // inside a gap of the source
      ++masked;
      continue;
    }
    if (how == Interpolation::kHold) {
      for (std::size_t c = 0; c < m; ++c) out.Set(c, k, src.value(c, i));
      continue;
    }
    const double alpha = (tau - t_src[i]) / (t_src[i + 1] - t_src[i]);
    for (std::size_t c = 0; c < m; ++c) {
      out.Set(c, k, src.value(c, i) + alpha * (src.value(c, i + 1) - src.value(c, i)));  // NaN stays NaN
    }
  }
  return out;
}

std::string ChannelLabel(const ChannelKey& key) {
  std::string label(ToString(key.role));
  if (!key.qualifier.empty()) label += ":" + key.qualifier;
  return label;
}

Assembled AssembleOnMaster(std::vector<Stream>& streams, std::size_t master, double gap_factor,
                           ImportReport& report) {
  Assembled out;
  Stream& lead = streams[master];
  out.time.t = lead.t;
  out.time.stamp_ns = lead.stamp_ns;
  for (std::size_t s = 0; s < streams.size(); ++s) {
    Stream& stream = streams[s];
    const bool same = s == master || stream.t == lead.t;
    const double max_step = gap_factor * MedianStep(stream.t);
    for (std::size_t c = 0; c < stream.channels.size(); ++c) {
      Channel& channel = stream.channels[c];
      if (same) {
        if (s != master) report.resamplings.push_back({ChannelLabel(channel.key), stream.report.path, "exact", 0});
        out.channels.push_back(std::move(channel));
        continue;
      }
      const Interpolation how = stream.interpolation[c];
      std::size_t masked = 0;
      channel.series = Resample(stream.t, channel.series, out.time.t, how, max_step, masked);
      report.resamplings.push_back({ChannelLabel(channel.key), stream.report.path,
                                    how == Interpolation::kHold ? "hold" : "linear", masked});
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
