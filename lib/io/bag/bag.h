#pragma once
// A bag, whatever its container (MCAP now; rosbag2's sqlite3 and ROS 1 bags plug in the same way):
// topics with their types and message definitions, then a stream of (topic, log time, publish
// time, bytes). Decoding the bytes is message_decoding's job (CDR for ROS 2), not the container's.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "zmpkit/core/diagnostics.h"

namespace zmpkit::bag {

struct BagTopic {
  std::string name;              ///< "/joint_states"
  std::string type;              ///< "sensor_msgs/msg/JointState" (MCAP: the schema's name)
  std::string schema_encoding;   ///< how `definition` is written: "ros2msg", "ros2idl", "ros1msg"; empty: none
  std::string definition;        ///< the message definition the bag carries
  std::string message_encoding;  ///< how messages are serialized: "cdr", "ros1"
  std::map<std::string, std::string> metadata;  ///< the container's per-topic data (MCAP channel metadata: QoS, ...)
  /// How many messages the container's index says the topic has, where it says (MCAP's Statistics).
  std::optional<std::uint64_t> indexed_message_count;
};

struct BagMessage {
  std::size_t topic{0};            ///< index into BagReader::topics()
  std::uint64_t log_time_ns{0};    ///< when the recorder got it [ns since the bag's epoch]
  std::uint64_t publish_time_ns{0};
  std::uint32_t sequence{0};
  std::span<const std::byte> data; ///< the serialized message; valid during the callback only
  std::uint64_t offset{0};         ///< where it is in the file (for a message in a chunk: the chunk's offset)
};

class BagReader {
 public:
  virtual ~BagReader() = default;
  virtual const std::string& path() const = 0;
  /// The topics known so far: every topic after Open when the container lists them up front (an
  /// MCAP summary, a sqlite3 topics table); else they grow while ReadMessages runs. Indexes never
  /// change, and a message's topic is here by the time the message is delivered.
  virtual const std::vector<BagTopic>& topics() const = 0;
  /// Delivers every message in storage order (not necessarily log-time order: the importer sorts
  /// and reports disorder). `on_message` returns false to stop. Returns false after an error.
  virtual bool ReadMessages(const std::function<bool(const BagMessage&)>& on_message, DiagnosticSink& sink) = 0;
};

}  // namespace zmpkit::bag
