#include "zmpkit/analysis/phases.h"

#include <algorithm>
#include <limits>
#include <tuple>

#include "zmpkit/core/assert.h"

namespace zmpkit {

std::string_view ToString(Phase phase) {
  switch (phase) {
    case Phase::kFlight:
      return "flight";
    case Phase::kSingleLeft:
      return "single_left";
    case Phase::kSingleRight:
      return "single_right";
    case Phase::kDouble:
      return "double";
  }
  ZMPKIT_DEMAND_MSG(false, "a Phase outside the enumeration");
  return {};
}

std::vector<Phase> ClassifyPhases(std::span<const std::uint8_t> left, std::span<const std::uint8_t> right) {
  ZMPKIT_DEMAND(left.size() == right.size());
  std::vector<Phase> phases(left.size());
  for (std::size_t i = 0; i < left.size(); ++i) {
    const bool l = left[i] != 0;
    const bool r = right[i] != 0;
    phases[i] = l ? (r ? Phase::kDouble : Phase::kSingleLeft) : (r ? Phase::kSingleRight : Phase::kFlight);
  }
  return phases;
}

std::vector<PhaseInterval> PhaseIntervals(std::span<const Phase> phases) {
  std::vector<PhaseInterval> intervals;
  std::size_t begin = 0;
  for (std::size_t i = 1; i <= phases.size(); ++i) {
    if (i == phases.size() || phases[i] != phases[begin]) {
      intervals.push_back({phases[begin], {begin, i}});
      begin = i;
    }
  }
  return intervals;
}

std::vector<Step> FindSteps(std::span<const ContactEvent> events) {
  std::vector<ContactEvent> sorted(events.begin(), events.end());
  std::sort(sorted.begin(), sorted.end(), [](const ContactEvent& a, const ContactEvent& b) {
    return std::tie(a.foot, a.sample) < std::tie(b.foot, b.sample);
  });
  std::vector<Step> steps;
  for (std::size_t i = 0; i < sorted.size(); ++i) {
    const ContactEvent& event = sorted[i];
    const bool same_foot_before = i > 0 && sorted[i - 1].foot == event.foot;
    if (same_foot_before) {
      ZMPKIT_DEMAND_MSG(sorted[i - 1].sample < event.sample && sorted[i - 1].kind != event.kind,
                        "a foot's contact events must alternate at increasing samples");
    }
    if (event.kind != ContactEventKind::kLiftoff) continue;
    const bool same_foot_after = i + 1 < sorted.size() && sorted[i + 1].foot == event.foot;
    if (!same_foot_after) continue;  // the log ends during this swing
    const ContactEvent& touchdown = sorted[i + 1];
    Step step{};
    step.foot = event.foot;
    step.liftoff_s = event.time_s;
    step.touchdown_s = touchdown.time_s;
    step.swing = {event.sample, touchdown.sample};
    if (same_foot_before) {
      step.stance_before = {sorted[i - 1].sample, event.sample};
      step.stance_begin_s = sorted[i - 1].time_s;
    } else {
      step.stance_before = {0, event.sample};
      step.stance_begin_s = std::numeric_limits<double>::quiet_NaN();
    }
    steps.push_back(step);
  }
  std::sort(steps.begin(), steps.end(), [](const Step& a, const Step& b) {
    return std::tie(a.swing.begin, a.foot) < std::tie(b.swing.begin, b.foot);
  });
  return steps;
}

}  // namespace zmpkit
