#include "zmpkit/core/trial.h"

#include <gtest/gtest.h>

namespace zmpkit {
namespace {

Channel MakeChannel(Role role, std::string qualifier, std::size_t samples) {
  Channel channel{{role, std::move(qualifier)}, "W", "test", Series({"x", "y", "z"}, samples)};
  for (std::size_t s = 0; s < samples; ++s) {
    for (std::size_t c = 0; c < 3; ++c) channel.series.Set(c, s, static_cast<double>(s + c));
  }
  return channel;
}

TimeBase MakeTime(std::vector<double> t) {
  TimeBase time;
  time.t = std::move(t);
  return time;
}

TEST(TrialTest, BuildsAndFindsChannelsByRoleAndQualifier) {
  CollectingSink sink;
  std::optional<Trial> trial = TrialBuilder("walk")
                                   .SetTime(MakeTime({0.0, 0.001, 0.002}))
                                   .AddChannel(MakeChannel(Role::kFootForce, "lfsensor", 3))
                                   .AddChannel(MakeChannel(Role::kFootForce, "rfsensor", 3))
                                   .AddChannel(MakeChannel(Role::kBasePosition, "", 3))
                                   .Build(sink);
  ASSERT_TRUE(trial) << (sink.diagnostics().empty() ? "" : Format(sink.diagnostics()[0]));
  EXPECT_EQ(trial->name(), "walk");
  EXPECT_EQ(trial->size(), 3u);
  ASSERT_NE(trial->Find(Role::kFootForce, "rfsensor"), nullptr);
  EXPECT_EQ(trial->Find(Role::kFootForce, "rfsensor")->key.qualifier, "rfsensor");
  EXPECT_NE(trial->Find(Role::kBasePosition), nullptr);
  EXPECT_EQ(trial->Find(Role::kFootMoment, "lfsensor"), nullptr);
  EXPECT_DOUBLE_EQ(trial->settings().gravity, kStandardGravity);
  EXPECT_FALSE(sink.has_errors());
}

TEST(TrialTest, RejectsTimeThatDoesNotIncrease) {
  CollectingSink sink;
  EXPECT_FALSE(TrialBuilder("t").SetTime(MakeTime({0.0, 0.002, 0.001})).Build(sink, "log.csv"));
  ASSERT_EQ(sink.error_count(), 1u);
  EXPECT_EQ(sink.diagnostics()[0].path, "log.csv");
  EXPECT_NE(sink.diagnostics()[0].message.find("sample 2"), std::string::npos);
}

TEST(TrialTest, RejectsChannelsOfAnotherLengthAndDuplicates) {
  CollectingSink sink;
  EXPECT_FALSE(TrialBuilder("t")
                   .SetTime(MakeTime({0.0, 0.001, 0.002}))
                   .AddChannel(MakeChannel(Role::kFootForce, "lfsensor", 2))
                   .AddChannel(MakeChannel(Role::kComPosition, "", 3))
                   .AddChannel(MakeChannel(Role::kComPosition, "", 3))
                   .Build(sink));
  EXPECT_EQ(sink.error_count(), 2u);
}

TEST(TrialTest, RejectsNonFiniteTime) {
  CollectingSink sink;
  EXPECT_FALSE(TrialBuilder("t").SetTime(MakeTime({0.0, std::nan(""), 0.002})).Build(sink));
  EXPECT_GE(sink.error_count(), 1u);
}

}  // namespace
}  // namespace zmpkit
