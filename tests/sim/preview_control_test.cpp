// Cart-table ZMP preview control (Kajita et al. 2003): the Riccati solution is one, and the
// cart-table ZMP of the generated CoM tracks the reference of a walk.

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "sim/footstep_plan.h"
#include "sim/leg_ik.h"
#include "sim/preview_control.h"
#include "sim/walking_pattern.h"

namespace zmpkit::sim {
namespace {

TEST(PreviewControlTest, SolvesTheRiccatiEquation) {
  const PreviewController controller(PreviewParams{});
  EXPECT_LT(controller.riccati_residual(), 1e-6);  // relative; P spans many decades
  EXPECT_EQ(controller.preview_samples(), 1600);
  // The preview gains fade: a reference change 1.6 s ahead barely matters any more.
  const std::vector<double>& gp = controller.gain_preview();
  EXPECT_GT(std::abs(gp.front()), 100 * std::abs(gp.back()));
  // Holding still over a constant reference needs no jerk: Σ Gp = Gx(0) (the static balance of
  // the incremental law's terms), to the preview's truncation.
  double sum = 0.0;
  for (double g : gp) sum += g;
  EXPECT_NEAR(sum, controller.gain_state()(0), 3e-3 * std::abs(sum));
}

TEST(PreviewControlTest, TheCartTableZmpTracksTheReferenceOfAWalk) {
  CountingSink sink;
  const std::optional<FootstepPlan> plan = MakeFootstepPlan(WalkParams{}, sink);
  ASSERT_TRUE(plan.has_value());
  const PreviewController controller(PreviewParams{});
  const double dt = controller.params().dt;
  const LegGeometry leg;
  std::vector<double> ref_x, ref_y;
  for (double t = 0.0; t <= plan->duration; t += dt) {
    const Eigen::Vector2d p = PlannedZmpAt(*plan, leg, t);
    ref_x.push_back(p.x());
    ref_y.push_back(p.y());
  }
  for (const std::vector<double>* ref : {&ref_x, &ref_y}) {
    const AxisTrajectory traj = TrackZmp(controller, *ref);
    double sum = 0.0, max_error = 0.0;
    for (std::size_t k = 0; k < ref->size(); ++k) {
      // The output is the cart-table ZMP of the generated CoM: p = c − (h/g) c̈.
      ASSERT_NEAR(traj.p[k], traj.c[k] - controller.params().com_height / controller.params().gravity * traj.cdd[k], 1e-12);
      const double e = traj.p[k] - (*ref)[k];
      sum += e * e;
      max_error = std::max(max_error, std::abs(e));
    }
    const double rms = std::sqrt(sum / static_cast<double>(ref->size()));
    EXPECT_LT(rms, 0.003) << "RMS ZMP tracking error [m]";
    EXPECT_LT(max_error, 0.02) << "worst ZMP tracking error [m] (at the reference's corners)";
    // At the end the CoM has come to rest over the final ZMP.
    EXPECT_NEAR(traj.c.back(), ref->back(), 1e-3);
    EXPECT_NEAR(traj.cd.back(), 0.0, 1e-3);
  }
}

}  // namespace
}  // namespace zmpkit::sim
