// The footstep plan: where the feet land and when, and clear errors for bad parameters.

#include <gtest/gtest.h>

#include "sim/footstep_plan.h"
#include "sim/leg_ik.h"
#include "sim/walking_pattern.h"

namespace zmpkit::sim {
namespace {

TEST(FootstepPlanTest, LaysOutFourStepsForward) {
  CollectingSink sink;
  const std::optional<FootstepPlan> plan = MakeFootstepPlan(WalkParams{}, sink);
  ASSERT_TRUE(plan.has_value());
  ASSERT_EQ(plan->steps.size(), 4u);
  const WalkParams w;
  for (std::size_t k = 0; k < 4; ++k) {
    const Footstep& s = plan->steps[k];
    EXPECT_EQ(s.swing, k % 2 == 0 ? Side::kRight : Side::kLeft);
    EXPECT_DOUBLE_EQ(s.to.x(), static_cast<double>(k + 1) * w.step_length);
    EXPECT_DOUBLE_EQ(s.to.y(), s.swing == Side::kLeft ? w.step_width / 2 : -w.step_width / 2);
    EXPECT_NEAR(s.t_swing_start - s.t_double_start, w.double_support_ratio * w.step_duration, 1e-12);
    EXPECT_NEAR(s.t_swing_end - s.t_double_start, w.step_duration, 1e-12);
  }
  EXPECT_DOUBLE_EQ(plan->FinalAnkle(Side::kLeft).x(), 4 * w.step_length);
  EXPECT_DOUBLE_EQ(plan->FinalAnkle(Side::kRight).x(), 3 * w.step_length);
  EXPECT_NEAR(plan->duration, w.initial_stance + 4 * w.step_duration + w.double_support_ratio * w.step_duration + w.final_stance, 1e-12);
}

TEST(FootstepPlanTest, ZmpContactsAndSwingFollowThePlan) {
  CollectingSink sink;
  const FootstepPlan plan = *MakeFootstepPlan(WalkParams{}, sink);
  const LegGeometry leg;
  const Footstep& first = plan.steps[0];
  // Standing: the ZMP between the soles' centres; single support: on the support sole's centre.
  EXPECT_TRUE(PlannedZmpAt(plan, leg, 0.0).isApprox(Eigen::Vector2d(leg.sole_ahead, 0.0)));
  const double mid_swing = 0.5 * (first.t_swing_start + first.t_swing_end);
  EXPECT_TRUE(PlannedZmpAt(plan, leg, mid_swing).isApprox(plan.start_left + Eigen::Vector2d(leg.sole_ahead, 0)));
  EXPECT_FALSE(PlannedContactAt(plan, Side::kRight, mid_swing));
  EXPECT_TRUE(PlannedContactAt(plan, Side::kLeft, mid_swing));
  const Eigen::Vector3d apex = PlannedAnkleAt(plan, leg, Side::kRight, mid_swing);
  EXPECT_NEAR(apex.z(), leg.ankle_to_sole + plan.params.step_height + plan.params.landing_clearance, 1e-12);
  EXPECT_NEAR(apex.x(), 0.5 * (first.from.x() + first.to.x()), 1e-12);
  // Lift-off is on the floor; touch-down is the landing clearance above it, set down after.
  EXPECT_NEAR(PlannedAnkleAt(plan, leg, Side::kRight, first.t_swing_start).z(), leg.ankle_to_sole, 1e-12);
  EXPECT_NEAR(PlannedAnkleAt(plan, leg, Side::kRight, first.t_swing_end).z(), leg.ankle_to_sole + plan.params.landing_clearance, 1e-12);
  EXPECT_NEAR(PlannedAnkleAt(plan, leg, Side::kRight, first.t_swing_end + 0.2).z(), leg.ankle_to_sole, 1e-12);
  EXPECT_NEAR(PlannedAnkleAt(plan, leg, Side::kRight, first.t_swing_end).x(), first.to.x(), 1e-12);
}

void ExpectRejected(WalkParams w, const std::string& option, const std::string& words) {
  CollectingSink sink;
  EXPECT_FALSE(MakeFootstepPlan(w, sink).has_value()) << option;
  ASSERT_GE(sink.diagnostics().size(), 1u) << option;
  EXPECT_EQ(sink.diagnostics()[0].path, option);
  EXPECT_NE(sink.diagnostics()[0].message.find(words), std::string::npos) << sink.diagnostics()[0].message;
}

TEST(FootstepPlanTest, BadParametersGiveClearErrors) {
  WalkParams w;
  w.step_duration = -0.8;
  ExpectRejected(w, "--step-duration", "positive");
  w = {};
  w.step_width = -0.18;
  ExpectRejected(w, "--step-width", "cross");
  w = {};
  w.step_width = 0.1;
  ExpectRejected(w, "--step-width", "too small");
  w = {};
  w.double_support_ratio = 1.2;
  ExpectRejected(w, "--double-support-ratio", "between 0 and 1");
  w = {};
  w.step_length = 0.5;
  ExpectRejected(w, "--step-length", "reach");
  w = {};
  w.steps = -1;
  ExpectRejected(w, "--steps", "0 to 100");
}

}  // namespace
}  // namespace zmpkit::sim
