#include "sim/walking_pattern.h"

#include <algorithm>
#include <cmath>

#include "sim/swing_trajectory.h"

namespace zmpkit::sim {

namespace {

Eigen::Vector2d SoleCentre(const LegGeometry& leg, const Eigen::Vector2d& ankle) {
  return ankle + Eigen::Vector2d(leg.sole_ahead, 0.0);
}

/// Where each ankle is just before step k (k = steps.size(): after the last step).
std::array<Eigen::Vector2d, kSides> AnklesBefore(const FootstepPlan& plan, std::size_t k) {
  std::array<Eigen::Vector2d, kSides> at = {plan.start_left, plan.start_right};
  for (std::size_t i = 0; i < k && i < plan.steps.size(); ++i) at[Index(plan.steps[i].swing)] = plan.steps[i].to;
  return at;
}

double Smoothstep(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return s * s * (3.0 - 2.0 * s);
}

}  // namespace

Eigen::Vector2d PlannedZmpAt(const FootstepPlan& plan, const LegGeometry& leg, double t) {
  const WalkParams& w = plan.params;
  const double t_double = w.double_support_ratio * w.step_duration;
  std::array<Eigen::Vector2d, kSides> at = AnklesBefore(plan, 0);
  Eigen::Vector2d previous = 0.5 * (SoleCentre(leg, at[0]) + SoleCentre(leg, at[1]));
  if (plan.steps.empty()) {
    const double t0 = w.initial_stance;
    if (w.sway_amplitude == 0.0 || t <= t0 || t >= t0 + w.sway_duration) return previous;
    // A sine sway, faded in over the first period and out over the last, so it starts from rest.
    const double s = t - t0;
    const double ramp = std::min(w.sway_period, w.sway_duration / 2);
    const double envelope = Smoothstep(s / ramp) * Smoothstep((w.sway_duration - s) / ramp);
    return previous + Eigen::Vector2d(0.0, w.sway_amplitude * envelope * std::sin(2.0 * kPi * s / w.sway_period));
  }
  for (std::size_t k = 0; k < plan.steps.size(); ++k) {
    const Footstep& step = plan.steps[k];
    at = AnklesBefore(plan, k);
    const Eigen::Vector2d support = SoleCentre(leg, at[Index(Other(step.swing))]);
    if (t < step.t_double_start) return previous;
    if (t < step.t_swing_start) {
      const double s = (t - step.t_double_start) / (step.t_swing_start - step.t_double_start);
      return previous + (support - previous) * s;
    }
    if (t < step.t_swing_end) return support;
    previous = support;
  }
  const double t_end = plan.steps.back().t_swing_end;
  at = AnklesBefore(plan, plan.steps.size());
  const Eigen::Vector2d middle = 0.5 * (SoleCentre(leg, at[0]) + SoleCentre(leg, at[1]));
  const double s = std::clamp((t - t_end) / t_double, 0.0, 1.0);
  return previous + (middle - previous) * s;
}

Eigen::Vector3d PlannedAnkleAt(const FootstepPlan& plan, const LegGeometry& leg, Side side, double t) {
  const WalkParams& w = plan.params;
  Eigen::Vector2d at = side == Side::kLeft ? plan.start_left : plan.start_right;
  double lift = 0.0;  // the landing clearance still to set down
  for (const Footstep& step : plan.steps) {
    if (step.swing != side) continue;
    if (t >= step.t_swing_end) {
      at = step.to;
      const double t_set = 0.5 * w.double_support_ratio * w.step_duration;
      lift = w.landing_clearance * (1.0 - Smoothstep((t - step.t_swing_end) / t_set));
      continue;
    }
    if (t > step.t_swing_start) {
      const double s = (t - step.t_swing_start) / (step.t_swing_end - step.t_swing_start);
      Eigen::Vector3d p = SwingPoint(step.from, step.to, w.step_height, s);
      p.z() += leg.ankle_to_sole + w.landing_clearance * Smoothstep(s / 0.2);
      return p;
    }
    break;
  }
  return {at.x(), at.y(), leg.ankle_to_sole + lift};
}

bool PlannedContactAt(const FootstepPlan& plan, Side side, double t) {
  for (const Footstep& step : plan.steps) {
    if (step.swing == side && t > step.t_swing_start && t < step.t_swing_end) return false;
  }
  return true;
}

JointVector SolveLegs(const LegGeometry& leg, const Eigen::Vector3d& p_WB,
                      const std::array<Eigen::Vector3d, kSides>& ankles, bool& reached) {
  JointVector q{};
  const RigidTransform X_WB = RigidTransform::FromTranslation(p_WB);
  for (Side side : {Side::kLeft, Side::kRight}) {
    const LegIkResult ik = SolveLegIk(leg, side, X_WB, RigidTransform::FromTranslation(ankles[Index(side)]));
    reached = reached && ik.reached;
    std::copy(ik.q.begin(), ik.q.end(), q.begin() + kLegJoints * Index(side));
  }
  return q;
}

Eigen::Vector3d PlannerModel::Com(const RigidTransform& X_WB, const JointVector& q) const {
  thread_local std::vector<Eigen::Vector3d> p_WLcom;
  link_coms(X_WB, q, p_WLcom);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double mass = 0.0;
  for (std::size_t i = 0; i < masses.size(); ++i) {
    sum += masses[i] * p_WLcom[i];
    mass += masses[i];
  }
  return sum / mass;
}

Eigen::Vector3d SolveBaseForCom(const LegGeometry& leg, const PlannerModel& model, const Eigen::Vector3d& p_WCom,
                                const std::array<Eigen::Vector3d, kSides>& ankles, const Eigen::Vector3d& guess,
                                JointVector& q, bool& reached) {
  // Fixed point p_B ← p_B + (c* − c(p_B)): the CoM moves almost one for one with the base (the
  // legs' share of the mass moves less), so a few iterations reach 1e-10 m.
  Eigen::Vector3d p_WB = guess;
  for (int iteration = 0; iteration < 20; ++iteration) {
    bool ok = true;
    q = SolveLegs(leg, p_WB, ankles, ok);
    const Eigen::Vector3d error = p_WCom - model.Com(RigidTransform::FromTranslation(p_WB), q);
    p_WB += error;
    if (error.norm() < 1e-10) break;
  }
  reached = true;
  q = SolveLegs(leg, p_WB, ankles, reached);
  return p_WB;
}

namespace {

/// Base positions and joint angles for the CoM path `com`, and the multi-body ZMP of the
/// resulting motion: Eq.4 of the paper over the links' CoMs, accelerations by central differences.
void SolveBodyAndZmp(const PlannerModel& model, const PatternParams& params, WalkingPattern& pattern) {
  const std::size_t n = pattern.size();
  const std::size_t links = model.masses.size();
  std::vector<std::vector<Eigen::Vector3d>> p_WLcom(n);
  Eigen::Vector3d guess = pattern.com[0] + Eigen::Vector3d(0, 0, 0.08);
  pattern.unreachable_samples = 0;
  for (std::size_t k = 0; k < n; ++k) {
    bool reached = true;
    guess = SolveBaseForCom(params.leg, model, pattern.com[k], pattern.ankle[k], guess, pattern.q[k], reached);
    pattern.p_WB[k] = guess;
    if (!reached) ++pattern.unreachable_samples;
    model.link_coms(RigidTransform::FromTranslation(guess), pattern.q[k], p_WLcom[k]);
  }
  const double g = params.preview.gravity, dt = pattern.dt;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t a = k == 0 ? 0 : k - 1, b = std::min(k + 1, n - 1);
    Eigen::Vector2d numerator = Eigen::Vector2d::Zero();
    double denominator = 0.0;
    for (std::size_t i = 0; i < links; ++i) {
      const Eigen::Vector3d& c = p_WLcom[k][i];
      // At the ends (one-sided) the pattern is at rest: zero acceleration.
      const Eigen::Vector3d acc = (a == k || b == k) ? Eigen::Vector3d::Zero()
                                                     : Eigen::Vector3d((p_WLcom[b][i] - 2 * c + p_WLcom[a][i]) / (dt * dt));
      const double m = model.masses[i];
      numerator += m * Eigen::Vector2d(c.x() * (acc.z() + g) - c.z() * acc.x(), c.y() * (acc.z() + g) - c.z() * acc.y());
      denominator += m * (acc.z() + g);
    }
    pattern.zmp_multibody[k] = numerator / denominator;
  }
}

}  // namespace

WalkingPattern MakeWalkingPattern(const FootstepPlan& plan, const PatternParams& params, const PlannerModel& model) {
  WalkingPattern pattern;
  const double dt = params.preview.dt;
  pattern.dt = dt;
  const std::size_t n = static_cast<std::size_t>(std::floor(plan.duration / dt + 1e-9)) + 1;
  pattern.t.resize(n);
  pattern.zmp_ref.resize(n);
  pattern.zmp_multibody.resize(n);
  pattern.com.resize(n);
  pattern.ankle.resize(n);
  pattern.contact.resize(n);
  pattern.p_WB.resize(n);
  pattern.q.resize(n);
  std::vector<double> ref_x(n), ref_y(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * dt;
    pattern.t[k] = t;
    pattern.zmp_ref[k] = PlannedZmpAt(plan, params.leg, t);
    ref_x[k] = pattern.zmp_ref[k].x();
    ref_y[k] = pattern.zmp_ref[k].y();
    for (Side side : {Side::kLeft, Side::kRight}) {
      pattern.ankle[k][Index(side)] = PlannedAnkleAt(plan, params.leg, side, t);
      pattern.contact[k][Index(side)] = PlannedContactAt(plan, side, t);
    }
  }
  const PreviewController controller(params.preview);
  const AxisTrajectory cx = TrackZmp(controller, ref_x);
  const AxisTrajectory cy = TrackZmp(controller, ref_y);
  for (std::size_t k = 0; k < n; ++k) pattern.com[k] = {cx.c[k], cy.c[k], params.preview.com_height};
  SolveBodyAndZmp(model, params, pattern);

  // Second stage (Kajita et al. 2003, §IV): the cart-table model ignores the legs, so the motion's
  // multi-body ZMP misses the reference; preview-track the negated miss and add it to the CoM.
  for (int pass = 0; pass < params.multibody_passes; ++pass) {
    std::vector<double> miss_x(n), miss_y(n);
    for (std::size_t k = 0; k < n; ++k) {
      miss_x[k] = pattern.zmp_ref[k].x() - pattern.zmp_multibody[k].x();
      miss_y[k] = pattern.zmp_ref[k].y() - pattern.zmp_multibody[k].y();
    }
    const AxisTrajectory dx = TrackZmp(controller, miss_x);
    const AxisTrajectory dy = TrackZmp(controller, miss_y);
    for (std::size_t k = 0; k < n; ++k) pattern.com[k] += Eigen::Vector3d(dx.c[k], dy.c[k], 0.0);
    SolveBodyAndZmp(model, params, pattern);
  }
  return pattern;
}

}  // namespace zmpkit::sim
