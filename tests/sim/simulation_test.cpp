// The sample simulator end to end: determinism, and the must-show points of issue #3 on full
// walk4 runs (a 5.9 s walk simulates in about a third of a second): no fall, the feet advance 4
// step lengths, quiet stance weighs m·g, the stabilizer cuts the ZMP error of a mismatched robot.

#include <cmath>
#include <cstring>
#include <filesystem>

#include <gtest/gtest.h>

#include "sim/metrics.h"
#include "sim/simulator.h"
#include "support/test_paths.h"
#include "zmpkit/io/importer.h"
#include "zmpkit/model/robot_model.h"

namespace zmpkit::sim {
namespace {

SimResult Simulate(const SimOptions& options) {
  CollectingSink sink;
  std::optional<SimResult> result = RunSimulation(options, sink);
  EXPECT_TRUE(result.has_value());
  for (const Diagnostic& d : sink.diagnostics()) ADD_FAILURE() << d.path << ": " << d.message;
  return result ? std::move(*result) : SimResult{};
}

/// Bitwise equality of two logs (same bytes, NaN included).
bool SameBits(const std::vector<LogSample>& a, const std::vector<LogSample>& b) {
  if (a.size() != b.size()) return false;
  auto same = [](const auto& x, const auto& y) { return std::memcmp(&x, &y, sizeof x) == 0; };
  for (std::size_t k = 0; k < a.size(); ++k) {
    const LogSample &p = a[k], &q = b[k];
    if (!same(p.t, q.t) || !same(p.q_meas, q.q_meas) || !same(p.tau, q.tau) || !same(p.q_cmd, q.q_cmd)) return false;
    for (std::size_t f = 0; f < kSides; ++f) {
      if (!same(p.F_S[f], q.F_S[f]) || !same(p.M_S[f], q.M_S[f]) || !same(p.cop_true[f], q.cop_true[f])) return false;
    }
    if (!same(p.p_WB, q.p_WB) || !same(p.com_true, q.com_true) || !same(p.cop_true_both, q.cop_true_both)) return false;
  }
  return true;
}

SimOptions ShortWalk() {
  SimOptions o;
  o.walk.steps = 1;
  o.walk.initial_stance = 0.4;
  o.walk.final_stance = 0.3;
  o.stabilizer = true;
  return o;
}

TEST(SimulationTest, IsDeterministicForASeed) {
  const SimResult a = Simulate(ShortWalk());
  const SimResult b = Simulate(ShortWalk());
  ASSERT_FALSE(a.log.empty());
  EXPECT_TRUE(SameBits(a.log, b.log));
  SimOptions other = ShortWalk();
  other.seed = 2;
  const SimResult c = Simulate(other);
  EXPECT_FALSE(SameBits(a.log, c.log)) << "another seed, other noise";
  // The seed changes the sensor noise, nothing physical... except through the stabilizer.
  other.stabilizer = false;
  SimOptions same_physics = ShortWalk();
  same_physics.stabilizer = false;
  EXPECT_EQ(Simulate(other).log.back().p_WB, Simulate(same_physics).log.back().p_WB);
}

TEST(SimulationTest, QuietStanceSensorsWeighTheWholeRobot) {
  SimOptions o;
  o.walk.steps = 0;
  o.walk.initial_stance = 1.0;
  o.walk.final_stance = 0.2;
  const SimResult r = Simulate(o);
  const TrialMetrics m = ComputeMetrics(r);
  EXPECT_NEAR(r.total_mass, 36.6, 1e-9);
  EXPECT_NEAR(m.quiet_fz_ratio, 1.0, 0.01) << "summed sensor Fz " << m.quiet_sensor_fz << " N";
  // The sensors read +Fz for a standing foot (hrpsys's sign).
  EXPECT_GT(r.log.back().F_S[0].z(), 100.0);
  EXPECT_GT(r.log.back().F_S[1].z(), 100.0);
}

class Walk4Test : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // The committed trials' conditions (samples/README.md): seed 1, logged at 100 Hz.
    SimOptions open;
    open.seed = 1;
    open.log_rate = 100.0;
    SimOptions stabilized = open;
    stabilized.stabilizer = true;
    open_ = new SimResult(Simulate(open));
    stabilized_ = new SimResult(Simulate(stabilized));
  }
  static void TearDownTestSuite() {
    delete open_;
    delete stabilized_;
  }
  static SimResult* open_;
  static SimResult* stabilized_;
};
SimResult* Walk4Test::open_ = nullptr;
SimResult* Walk4Test::stabilized_ = nullptr;

TEST_F(Walk4Test, BothModesWalkFourStepsWithoutFalling) {
  for (const SimResult* r : {open_, stabilized_}) {
    SCOPED_TRACE(r->options.stabilizer ? "stabilized" : "open loop");
    const TrialMetrics m = ComputeMetrics(*r);
    EXPECT_FALSE(r->fell);
    EXPECT_NEAR(r->end_time, r->plan.duration, 1e-9);
    EXPECT_GT(m.min_base_height, 0.55) << "the base stays above 0.55 m (it walks at about 0.6 m)";
    const double L = r->plan.params.step_length;
    // The left foot lands last, 4 step lengths ahead; the right foot 3.
    EXPECT_NEAR(m.advance[0], 4 * L, 0.05 * 4 * L);
    EXPECT_NEAR(m.advance[1], 3 * L, 0.05 * 3 * L);
    EXPECT_EQ(r->ik_unreachable, 0);
  }
}

// The must-show point, from the ground-truth CoP, on the committed trials' conditions:
// the hip feedback alone cannot follow the landing and double-support transients; the ankle
// damping and foot force difference controls (stabilizer.h) can.
TEST_F(Walk4Test, TheStabilizerCutsTheWalkZmpErrorByAtLeastThirtyPercent) {
  const TrialMetrics open = ComputeMetrics(*open_);
  const TrialMetrics stabilized = ComputeMetrics(*stabilized_);
  ASSERT_GT(open.rms_samples, 400u);  // 4.9 s at 100 Hz, the CoP defined (both feet never off)
  EXPECT_LE(stabilized.rms_zmp, 0.7 * open.rms_zmp)
      << "open " << 1e3 * open.rms_zmp << " mm, stabilized " << 1e3 * stabilized.rms_zmp << " mm";
}

TEST(StabilizerTest, BringsTheZmpOfASwayingMismatchedRobotBackToTheReference) {
  // Quiet double-support sway with the default torso mismatch: the stabilizer removes the ZMP
  // bias the heavier-in-front torso causes.
  SimOptions o;
  o.walk.steps = 0;
  o.walk.sway_amplitude = 0.05;
  o.walk.sway_duration = 4.0;
  const SimResult open = Simulate(o);
  o.stabilizer = true;
  const SimResult stabilized = Simulate(o);
  const TrialMetrics m_open = ComputeMetrics(open), m_stab = ComputeMetrics(stabilized);
  EXPECT_FALSE(open.fell);
  EXPECT_FALSE(stabilized.fell);
  EXPECT_LE(m_stab.rms_zmp, 0.7 * m_open.rms_zmp)
      << "open " << 1e3 * m_open.rms_zmp << " mm, stabilized " << 1e3 * m_stab.rms_zmp << " mm";
}

TEST_F(Walk4Test, TheUnloadingFootCarriesNearlyNothingAtSupportChanges) {
  // The paper's Fig.6 phenomenon: just before lift-off the unloading foot's Fz tends to zero,
  // where τ/F is meaningless.
  const TrialMetrics m = ComputeMetrics(*open_);
  EXPECT_LT(m.min_planned_contact_fz, 20.0);
}

TEST(CommittedTrialTest, Walk4StabilizedImportsAndItsQuietStanceWeighsTheRobot) {
  // The committed trial reads back through zmpkit's importer on any checkout: its manifest
  // names the robot relative to itself.
  CollectingSink sink;
  const std::optional<ImportedTrial> imported =
      ImportTrial(zmpkit::testing::Samples("trials/walk4-stabilized"), ImportOptions{}, sink);
  for (const Diagnostic& d : sink.diagnostics()) {
    if (d.severity == Severity::kError) ADD_FAILURE() << Format(d);
  }
  ASSERT_TRUE(imported.has_value());
  const Trial& trial = imported->trial;
  ASSERT_TRUE(trial.model() != nullptr) << "the manifest's robot was not loaded";
  EXPECT_EQ(std::filesystem::path(trial.model()->source_path).filename(), "zmpbot.wrl") << "the VRML source of truth";
  const Channel* left = trial.Find(Role::kFootForce, "lfsensor");
  const Channel* right = trial.Find(Role::kFootForce, "rfsensor");
  ASSERT_TRUE(left != nullptr && right != nullptr);
  const double weight = trial.model()->TotalMass() * trial.settings().gravity;
  double sum = 0.0;
  int n = 0;
  // The first second stands still; its first half lets the robot settle on the floor (it
  // starts at rest just touching it), the second half is the quiet stance the metrics use.
  for (std::size_t k = 0; k < trial.size() && trial.time().t[k] < 1.0; ++k) {
    if (trial.time().t[k] < 0.5) continue;
    sum += left->series.value(2, k) + right->series.value(2, k);
    ++n;
  }
  ASSERT_GE(n, 40);  // 0.5 s at 100 Hz
  EXPECT_NEAR(sum / n / weight, 1.0, 0.01) << "mean summed Fz " << sum / n << " N, m g " << weight << " N";
}

}  // namespace
}  // namespace zmpkit::sim
