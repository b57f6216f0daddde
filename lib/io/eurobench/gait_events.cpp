#include "io/eurobench/gait_events.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

namespace zmpkit::io::eurobench {

namespace {

int Line(const YAML::Node& node) { return node.Mark().line >= 0 ? node.Mark().line + 1 : 0; }

}  // namespace

std::optional<GaitEvents> ReadGaitEvents(const std::filesystem::path& path, DiagnosticSink& sink) {
  const std::string where = path.string();
  YAML::Node root;
  try {
    root = YAML::LoadFile(where);
  } catch (const YAML::BadFile&) {
    sink.Error(where, 0, 0, "cannot read the file");
    return std::nullopt;
  } catch (const YAML::Exception& e) {
    sink.Error(where, e.mark.line >= 0 ? e.mark.line + 1 : 0, e.mark.column >= 0 ? e.mark.column + 1 : 0,
               fmt::format("not YAML: {}", e.msg));
    return std::nullopt;
  }
  if (!root.IsMap()) {
    sink.Error(where, 1, 0, "not a gait events file: expected l_heel_strike, l_toe_off, r_heel_strike, r_toe_off lists");
    return std::nullopt;
  }
  GaitEvents events;
  bool ok = true;
  const auto read = [&](const char* key, std::vector<double>& times) {
    const YAML::Node node = root[key];
    if (!node) return;
    if (!node.IsSequence()) {
      sink.Error(where, Line(node), 0, fmt::format("'{}' is not a list of times [s]", key));
      ok = false;
      return;
    }
    for (std::size_t i = 0; i < node.size(); ++i) {
      double t = 0.0;
      if (!node[i].IsScalar() || !YAML::convert<double>::decode(node[i], t) || !std::isfinite(t)) {
        sink.Error(where, Line(node[i]), node[i].Mark().column + 1, fmt::format("{}[{}] is not a finite time [s]", key, i));
        ok = false;
        return;
      }
      times.push_back(t);
    }
  };
  read("l_heel_strike", events.left.heel_strike);
  read("l_toe_off", events.left.toe_off);
  read("r_heel_strike", events.right.heel_strike);
  read("r_toe_off", events.right.toe_off);
  for (const auto& entry : root) {
    const std::string key = entry.first.IsScalar() ? entry.first.Scalar() : std::string("?");
    if (key != "l_heel_strike" && key != "l_toe_off" && key != "r_heel_strike" && key != "r_toe_off") {
      sink.Warning(where, Line(entry.first), 0, fmt::format("'{}' ignored: a gait events file has l_heel_strike, "
                                                            "l_toe_off, r_heel_strike and r_toe_off", key));
    }
  }
  if (!ok) return std::nullopt;
  return events;
}

std::vector<double> ContactOnStamps(const FootEvents& events, std::span<const double> t, const std::string& foot,
                                    std::vector<std::string>& notes) {
  struct Event {
    double t;
    bool strike;
  };
  std::vector<Event> all;
  for (double s : events.heel_strike) all.push_back({s, true});
  for (double s : events.toe_off) all.push_back({s, false});
  std::stable_sort(all.begin(), all.end(), [](const Event& a, const Event& b) { return a.t < b.t; });
  std::vector<double> contact(t.size(), 0.0);
  if (all.empty() || t.empty()) return contact;
  std::size_t outside = 0, repeated = 0;
  bool state = !all.front().strike;  // a foot that first lifts off was standing
  std::size_t from = 0;
  for (std::size_t e = 0; e < all.size(); ++e) {
    if (all[e].t < t.front() || all[e].t > t.back()) ++outside;
    if (e > 0 && all[e].strike == all[e - 1].strike) ++repeated;
    const std::size_t at = static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), all[e].t) - t.begin());
    for (std::size_t k = from; k < at && k < t.size(); ++k) contact[k] = state ? 1.0 : 0.0;
    from = std::max(from, at);
    state = all[e].strike;
  }
  for (std::size_t k = from; k < t.size(); ++k) contact[k] = state ? 1.0 : 0.0;
  if (outside > 0) {
    notes.push_back(fmt::format("gait events: {} of the {} foot's events lie outside pos.csv's span {:.4f}..{:.4f} s",
                                outside, foot, t.front(), t.back()));
  }
  if (repeated > 0) {
    notes.push_back(fmt::format("gait events: the {} foot has {} heel strikes or toe offs in a row (no event of the other "
                                "kind between); each sets the state it names",
                                foot, repeated));
  }
  return contact;
}

}  // namespace zmpkit::io::eurobench
