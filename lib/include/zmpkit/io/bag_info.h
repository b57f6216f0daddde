#pragma once
/// @file
/// What a ROS bag holds, without importing it as a trial: each topic's type, message count, rate
/// and whether zmpkit can decode its messages (the definition the bag carries parsed, every
/// message decoded). `zmpkit info walk.mcap` prints it. MCAP files now (a file, or a rosbag2
/// folder of them); rosbag2's sqlite3 and ROS 1 bags are to come (issue 19).

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "zmpkit/core/diagnostics.h"

namespace zmpkit {

struct BagTopicInfo {
  std::string topic;
  std::string type;              ///< "sensor_msgs/msg/JointState"
  std::string schema_encoding;   ///< "ros2msg", ...
  std::string message_encoding;  ///< "cdr", ...
  std::uint64_t messages{0};
  double t_first{0.0}, t_last{0.0};  ///< log times [s since the bag's epoch]; NaN without messages
  double span_s{0.0};            ///< t_last - t_first, from the exact nanoseconds; NaN without messages
  double rate_hz{0.0};           ///< (messages - 1) / (t_last - t_first); NaN with fewer than 2 messages or no span
  std::uint64_t out_of_order{0}; ///< messages whose log time is before the previous one's on the topic
  /// Decoding: empty when every message decoded, else why not (the definition does not parse, an
  /// encoding zmpkit does not decode, or the first message that failed and how many did).
  std::string decode_problem;
  std::size_t numeric_fields{0}; ///< numbers in the topic's first message (flattened: `position[3]`, ...)
};

struct BagInfo {
  std::vector<std::string> files;  ///< the container files read, in order
  std::string format;              ///< "mcap"
  std::string profile, library;    ///< MCAP header of the first file
  std::uint64_t messages{0};
  std::vector<BagTopicInfo> topics;  ///< by topic name
};

/// True when `path` is a bag zmpkit reads: a file starting with MCAP's magic, or a folder (a
/// rosbag2 bag) holding .mcap files.
bool IsBag(const std::filesystem::path& path);

/// Reads every message of the bag once. nullopt after an error (to `sink`, naming the file and
/// byte offset); problems that leave the listing usable are warnings.
std::optional<BagInfo> ReadBagInfo(const std::filesystem::path& path, DiagnosticSink& sink);

}  // namespace zmpkit
