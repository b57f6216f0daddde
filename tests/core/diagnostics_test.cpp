#include "zmpkit/core/diagnostics.h"

#include <gtest/gtest.h>

namespace zmpkit {
namespace {

TEST(DiagnosticsTest, FormatsLikeACompiler) {
  EXPECT_EQ(Format({Severity::kError, "walk.csv", 35, 12, {}, "not a number (\"n/a\")"}),
            "walk.csv:35:12: error: not a number (\"n/a\")");
  EXPECT_EQ(Format({Severity::kWarning, "robot.urdf", 7, 0, {}, "no inertial"}),
            "robot.urdf:7: warning: no inertial");
  EXPECT_EQ(Format({Severity::kNote, "a.wrl", 0, 0, {}, "x"}), "a.wrl: note: x");
  EXPECT_EQ(Format({Severity::kError, "", 0, 0, {}, "x"}), "<input>: error: x");
  EXPECT_EQ(Format({Severity::kError, "log.csv", 2, 3, "p_WFl.x", "NaN"}), "log.csv:2:3: error: [p_WFl.x] NaN");
}

TEST(DiagnosticsTest, CollectingSinkCountsBySeverity) {
  CollectingSink sink;
  EXPECT_FALSE(sink.has_errors());
  sink.Warning("a", 1, 1, "w");
  sink.Error("a", 2, 1, "e1");
  sink.Error("a", 3, 1, "e2");
  sink.Note("a", 4, 1, "n");
  EXPECT_EQ(sink.error_count(), 2u);
  EXPECT_EQ(sink.warning_count(), 1u);
  EXPECT_EQ(sink.CountOf(Severity::kNote), 1u);
  ASSERT_EQ(sink.diagnostics().size(), 4u);
  EXPECT_EQ(sink.diagnostics()[1].line, 2);
  EXPECT_TRUE(sink.has_errors());
  sink.Clear();
  EXPECT_FALSE(sink.has_errors());
}

TEST(DiagnosticsTest, CountingSinkForgetsButCounts) {
  CountingSink sink;
  sink.Error("a", 1, 1, "e");
  sink.Warning("a", 1, 1, "w");
  sink.Warning("a", 1, 1, "w");
  EXPECT_EQ(sink.errors(), 1u);
  EXPECT_EQ(sink.warnings(), 2u);
}

}  // namespace
}  // namespace zmpkit
