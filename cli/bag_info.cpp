// `zmpkit info BAG`: a ROS bag's topics (type, messages, rate, whether zmpkit decodes them), for
// bags given to `info` before the bag importer exists (issue 19); the listing comes from
// zmpkit/io/bag_info.h, this file only prints it.

#include "bag_info.h"

#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "exit_codes.h"
#include "zmpkit/io/bag_info.h"

namespace zmpkit::cli {

namespace {

// NaN (no rate, no messages) as JSON null, never a made-up number.
nlohmann::json Number(double value) { return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr); }

constexpr const char* kNotMapped = "not mapped: zmpkit does not yet import ROS bags as trials (issue 19), only lists them";

}  // namespace

int RunBagInfo(const std::string& path, bool json) {
  CollectingSink sink;
  const std::optional<BagInfo> info = ReadBagInfo(path, sink);
  PrintDiagnostics(sink);
  if (!info) return static_cast<int>(kBadInput);
  if (json) {
    nlohmann::json topics = nlohmann::json::array();
    for (const BagTopicInfo& t : info->topics) {
      topics.push_back({{"topic", t.topic}, {"type", t.type}, {"schema_encoding", t.schema_encoding},
                        {"message_encoding", t.message_encoding}, {"messages", t.messages}, {"t_first", Number(t.t_first)},
                        {"t_last", Number(t.t_last)}, {"span_s", Number(t.span_s)}, {"rate_hz", Number(t.rate_hz)}, {"out_of_order", t.out_of_order},
                        {"decodes", t.decode_problem.empty()}, {"decode_problem", t.decode_problem},
                        {"numeric_fields", t.numeric_fields}, {"mapped_to", nullptr}, {"why_not_mapped", kNotMapped}});
    }
    fmt::print("{}\n", nlohmann::json{{"bag", path}, {"format", info->format}, {"files", info->files}, {"profile", info->profile},
                                      {"library", info->library}, {"messages", info->messages}, {"topics", topics}}
                           .dump(2));
    return static_cast<int>(kSuccess);
  }
  fmt::print("{}: {} bag, {} file{}, profile '{}', written by '{}', {} messages, {} topics\n", path, info->format,
             info->files.size(), info->files.size() == 1 ? "" : "s", info->profile, info->library, info->messages,
             info->topics.size());
  for (const BagTopicInfo& t : info->topics) {
    const std::string rate = std::isfinite(t.rate_hz) ? fmt::format("{:.4g} Hz", t.rate_hz) : "no rate";
    const std::string span = std::isfinite(t.span_s) ? fmt::format("{:.6g} s", t.span_s) : "no span";
    fmt::print("  {} [{}]: {} messages, {}, over {}{}\n", t.topic, t.type, t.messages, rate, span,
               t.out_of_order ? fmt::format(", {} out of log-time order", t.out_of_order) : "");
    fmt::print("    {}\n", t.decode_problem.empty()
                               ? fmt::format("decodes ({} {}, {} numeric fields in the first message)", t.schema_encoding,
                                             t.message_encoding, t.numeric_fields)
                               : "does not decode: " + t.decode_problem);
  }
  fmt::print("{}\n", kNotMapped);
  return static_cast<int>(kSuccess);
}

}  // namespace zmpkit::cli
