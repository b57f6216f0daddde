// The bag listing of `zmpkit info`: one pass over the messages, each decoded by its topic's
// definition, so that "decodes" means every message did.

#include "zmpkit/io/bag_info.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>

#include <fmt/format.h>

#include "io/bag/cdr_decoder.h"
#include "io/bag/mcap_bag.h"
#include "io/bag/mcap_records.h"
#include "io/bag/ros2msg.h"

namespace zmpkit {

namespace {

bool HasMcapMagic(const std::filesystem::path& path) {
  char head[8] = {};
  std::ifstream in(path, std::ios::binary);
  return in.read(head, 8) && std::memcmp(head, bag::mcap::kMagic, 8) == 0;
}

std::vector<std::filesystem::path> McapFiles(const std::filesystem::path& path) {
  std::vector<std::filesystem::path> files;
  std::error_code ec;
  if (!std::filesystem::is_directory(path, ec)) return {path};
  for (const auto& entry : std::filesystem::directory_iterator(path, ec)) {
    if (entry.path().extension() == ".mcap") files.push_back(entry.path());
  }
  // rosbag2 numbers its files name_0, name_1, ... name_10: by number, not as text.
  const auto number = [](const std::filesystem::path& p) {
    const std::string stem = p.stem().string();
    const std::size_t underscore = stem.find_last_of('_');
    if (underscore == std::string::npos) return -1L;
    const std::string digits = stem.substr(underscore + 1);
    return digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos ? -1L : std::stol(digits);
  };
  std::sort(files.begin(), files.end(), [&](const auto& a, const auto& b) {
    return std::pair(number(a), a.string()) < std::pair(number(b), b.string());
  });
  return files;
}

// Per topic of the whole bag (a topic may be in several files, under other channel ids).
struct TopicState {
  BagTopicInfo info;
  std::optional<bag::ros2::MessageDefinition> definition;
  bool definition_tried{false};
  std::uint64_t failed{0};
  std::string first_failure;
  std::uint64_t last_ns{0}, first_ns{0}, end_ns{0};  // log times kept as integers: epoch nanoseconds do not fit a double
};

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

bool IsBag(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    const auto files = McapFiles(path);
    return !files.empty() && HasMcapMagic(files.front());
  }
  return std::filesystem::is_regular_file(path, ec) && HasMcapMagic(path);
}

std::optional<BagInfo> ReadBagInfo(const std::filesystem::path& path, DiagnosticSink& sink) {
  const std::vector<std::filesystem::path> files = McapFiles(path);
  if (files.empty()) {
    sink.Error(path.string(), 0, 0, "a folder without .mcap files: not a bag zmpkit reads (MCAP only, for now)");
    return std::nullopt;
  }
  BagInfo info;
  info.format = "mcap";
  std::map<std::string, TopicState> topics;
  for (const std::filesystem::path& file : files) {
    auto mcap = bag::mcap::McapFile::Open(file, {}, sink);
    if (!mcap) return std::nullopt;
    if (info.files.empty()) info.profile = mcap->header().profile, info.library = mcap->header().library;
    info.files.push_back(file.string());
    auto reader = bag::McapBag(std::move(mcap), {});
    const bool ok = reader->ReadMessages(
        [&](const bag::BagMessage& m) {
          const bag::BagTopic& topic = reader->topics()[m.topic];
          TopicState& state = topics[topic.name];
          BagTopicInfo& t = state.info;
          if (t.messages == 0 && t.topic.empty()) {
            t.topic = topic.name, t.type = topic.type, t.schema_encoding = topic.schema_encoding;
            t.message_encoding = topic.message_encoding;
          }
          if (t.messages > 0 && m.log_time_ns < state.last_ns) ++t.out_of_order;
          state.first_ns = t.messages == 0 ? m.log_time_ns : std::min(state.first_ns, m.log_time_ns);
          state.end_ns = t.messages == 0 ? m.log_time_ns : std::max(state.end_ns, m.log_time_ns);
          state.last_ns = m.log_time_ns;
          ++t.messages;
          ++info.messages;
          if (!state.definition_tried) {
            state.definition_tried = true;
            if (topic.schema_encoding != "ros2msg") {
              t.decode_problem = fmt::format("definitions in \"{}\" are not decoded by zmpkit (it reads ros2msg)", topic.schema_encoding);
            } else if (topic.message_encoding != "cdr") {
              t.decode_problem = fmt::format("messages in \"{}\" are not decoded by zmpkit (it reads cdr)", topic.message_encoding);
            } else {
              CollectingSink definition_sink;
              state.definition = bag::ros2::ParseRos2Msg(topic.type, topic.definition, fmt::format("{} [{}]", file.string(), topic.name),
                                                         definition_sink);
              for (Diagnostic d : definition_sink.diagnostics()) {
                d.severity = Severity::kWarning;  // the listing goes on; the topic says it does not decode
                sink.Report(d);
              }
              if (!state.definition) t.decode_problem = "its message definition does not parse";
            }
          }
          if (!state.definition) return true;
          bag::cdr::FlatMessage flat;
          const bag::cdr::DecodeResult result = bag::cdr::Flatten(*state.definition, m.data, flat);
          if (!result.ok() || result.trailing_bytes > 3) {
            if (state.failed++ == 0) {
              state.first_failure = fmt::format("byte {} (log time {} ns): {}", m.offset, m.log_time_ns,
                                                result.ok() ? fmt::format("{} bytes after the last field", result.trailing_bytes)
                                                            : result.error);
            }
          } else if (t.messages - state.failed == 1) {
            t.numeric_fields = flat.numbers.size();
          }
          return true;
        },
        sink);
    if (!ok) return std::nullopt;
    for (const bag::BagTopic& topic : reader->topics()) {  // channels without messages are listed too
      BagTopicInfo& t = topics[topic.name].info;
      if (!t.topic.empty()) continue;
      t.topic = topic.name, t.type = topic.type, t.schema_encoding = topic.schema_encoding;
      t.message_encoding = topic.message_encoding;
    }
  }
  for (auto& [name, state] : topics) {
    BagTopicInfo& t = state.info;
    if (state.failed > 0) {
      t.decode_problem = fmt::format("{} of {} messages do not decode; the first at {}", state.failed, t.messages, state.first_failure);
    }
    const std::uint64_t span_ns = state.end_ns - state.first_ns;
    t.rate_hz = t.messages >= 2 && span_ns > 0 ? static_cast<double>(t.messages - 1) / (static_cast<double>(span_ns) * 1e-9) : kNaN;
    t.t_first = t.messages == 0 ? kNaN : static_cast<double>(state.first_ns) * 1e-9;
    t.t_last = t.messages == 0 ? kNaN : static_cast<double>(state.end_ns) * 1e-9;
    t.span_s = t.messages == 0 ? kNaN : static_cast<double>(span_ns) * 1e-9;
    if (t.messages == 0 && t.decode_problem.empty()) t.decode_problem = "no messages to decode";
    info.topics.push_back(std::move(t));
  }
  return info;
}

}  // namespace zmpkit
