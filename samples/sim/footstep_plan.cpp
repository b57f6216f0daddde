#include "sim/footstep_plan.h"

#include <cmath>

#include <fmt/format.h>

namespace zmpkit::sim {

Eigen::Vector2d FootstepPlan::FinalAnkle(Side side) const {
  Eigen::Vector2d p = side == Side::kLeft ? start_left : start_right;
  for (const Footstep& step : steps) {
    if (step.swing == side) p = step.to;
  }
  return p;
}

std::optional<FootstepPlan> MakeFootstepPlan(const WalkParams& params, DiagnosticSink& sink) {
  int errors = 0;
  // Options are named as the command line spells them, so the message points at what to fix.
  auto fail = [&](const char* option, std::string message) {
    sink.Error(option, 0, 0, std::move(message));
    ++errors;
  };
  auto finite = [](double v) { return std::isfinite(v); };
  if (params.steps < 0 || params.steps > 100) {
    fail("--steps", fmt::format("the number of steps must be 0 to 100, not {}", params.steps));
  }
  if (!finite(params.step_duration) || params.step_duration <= 0.0) {
    fail("--step-duration", fmt::format("a step must last a positive time, not {} s", params.step_duration));
  } else if (params.step_duration < 0.3 || params.step_duration > 5.0) {
    fail("--step-duration", fmt::format("a step of {} s is outside the 0.3-5 s this robot can walk", params.step_duration));
  }
  if (!finite(params.double_support_ratio) || params.double_support_ratio <= 0.0 || params.double_support_ratio >= 1.0) {
    fail("--double-support-ratio",
         fmt::format("the double-support ratio must lie strictly between 0 and 1, not {}", params.double_support_ratio));
  }
  if (!finite(params.step_width) || params.step_width < kMinStepWidth) {
    fail("--step-width", params.step_width < 0.0
                             ? fmt::format("a step width of {} m makes the feet cross; it must be at least {} m",
                                           params.step_width, kMinStepWidth)
                             : fmt::format("a step width of {} m is too small: the 0.12 m wide soles would collide "
                                           "(at least {} m)", params.step_width, kMinStepWidth));
  } else if (params.step_width > 0.3) {
    fail("--step-width", fmt::format("a step width of {} m is beyond the hips' reach (at most 0.3 m)", params.step_width));
  }
  if (!finite(params.step_length) || std::abs(params.step_length) > kMaxStepLength) {
    fail("--step-length", fmt::format("a step length of {} m is beyond the leg's reach (|length| <= {} m)",
                                      params.step_length, kMaxStepLength));
  }
  if (!finite(params.step_height) || params.step_height <= 0.0 || params.step_height > 0.15) {
    fail("--step-height", fmt::format("the swing height must be in (0, 0.15] m, not {} m", params.step_height));
  }
  if (!finite(params.initial_stance) || params.initial_stance < 0.2) {
    fail("--initial-stance", fmt::format("the initial stance must last at least 0.2 s, not {} s", params.initial_stance));
  }
  if (!finite(params.final_stance) || params.final_stance < 0.2) {
    fail("--final-stance", fmt::format("the final stance must last at least 0.2 s, not {} s", params.final_stance));
  }
  if (params.steps == 0 && params.sway_amplitude != 0.0) {
    const double half_support = params.step_width / 2 + 0.06;  // the soles' outer edges
    if (!finite(params.sway_amplitude) || std::abs(params.sway_amplitude) > 0.8 * half_support) {
      fail("--sway-amplitude", fmt::format("a sway of {} m leaves the support polygon (at most {:.3f} m)",
                                           params.sway_amplitude, 0.8 * half_support));
    }
    if (!finite(params.sway_period) || params.sway_period < 0.5) {
      fail("--sway-period", fmt::format("the sway period must be at least 0.5 s, not {} s", params.sway_period));
    }
    if (!finite(params.sway_duration) || params.sway_duration <= 0.0) {
      fail("--sway-duration", fmt::format("the sway must last a positive time, not {} s", params.sway_duration));
    }
  }
  if (errors > 0) return std::nullopt;

  FootstepPlan plan;
  plan.params = params;
  plan.start_left = {0.0, params.step_width / 2};
  plan.start_right = {0.0, -params.step_width / 2};
  Eigen::Vector2d at[kSides] = {plan.start_left, plan.start_right};
  const double t_double = params.double_support_ratio * params.step_duration;
  double t = params.initial_stance;
  Side swing = params.first_swing;
  double front_x = 0.0;
  for (int k = 0; k < params.steps; ++k) {
    Footstep step;
    step.swing = swing;
    step.from = at[Index(swing)];
    front_x += params.step_length;
    step.to = {front_x, step.from.y()};
    step.t_double_start = t;
    step.t_swing_start = t + t_double;
    step.t_swing_end = t + params.step_duration;
    plan.steps.push_back(step);
    at[Index(swing)] = step.to;
    t += params.step_duration;
    swing = Other(swing);
  }
  if (params.steps == 0 && params.sway_amplitude != 0.0) t += params.sway_duration;
  // The last touch-down is followed by one double-support shift to the middle, then the stance.
  plan.duration = t + (params.steps > 0 ? t_double : 0.0) + params.final_stance;
  return plan;
}

}  // namespace zmpkit::sim
