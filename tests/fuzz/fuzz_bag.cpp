// libFuzzer targets of the ROS bag readers (lib/io/bag). ZMPKIT_FUZZ_BAG picks one:
// - mcap: the input is an MCAP file, read from memory (framing, summary, every record, chunks),
//   every message delivered and, where its topic's definition is ros2msg, parsed and decoded as CDR.
//   CRCs are not checked, so that the fuzzer reaches past them into the records.
// - cdr: the input is a ros2msg definition, a NUL byte, then one CDR message decoded by it.
// Any crash, sanitizer report or InternalError is a bug; diagnostics are the expected outcome.

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "io/bag/cdr_decoder.h"
#include "io/bag/mcap_bag.h"
#include "io/bag/ros2msg.h"

namespace {

class NullVisitor final : public zmpkit::bag::cdr::Visitor {
 public:
  void Value(std::string_view, const zmpkit::bag::cdr::Scalar& value) override { sum_ += value.ToDouble(); }
  void Text(std::string_view path, std::string_view text) override { sum_ += static_cast<double>(path.size() + text.size()); }

 private:
  double sum_{0.0};
};

void FuzzMcap(const std::uint8_t* data, std::size_t size) {
  using namespace zmpkit;
  std::vector<std::byte> bytes(size);
  if (size > 0) std::memcpy(bytes.data(), data, size);
  CountingSink sink;
  bag::McapBagOptions options;
  options.read.verify_crcs = false;
  options.read.allow_truncated = (size % 2) == 1;
  auto file = bag::mcap::McapFile::FromBytes(std::move(bytes), "fuzz.mcap", options.read, sink);
  if (!file) return;
  const bool indexed = !file->summary().chunk_indexes.empty() && (size % 3) == 0;
  options.strategy = indexed ? bag::McapBagOptions::Strategy::kChunkIndex : bag::McapBagOptions::Strategy::kScan;
  auto reader = bag::McapBag(std::move(file), options);
  std::map<std::size_t, std::optional<bag::ros2::MessageDefinition>> definitions;
  reader->ReadMessages(
      [&](const bag::BagMessage& m) {
        auto [it, added] = definitions.try_emplace(m.topic);
        const bag::BagTopic& topic = reader->topics()[m.topic];
        if (added && topic.schema_encoding == "ros2msg") it->second = bag::ros2::ParseRos2Msg(topic.type, topic.definition, "fuzz", sink);
        if (it->second) {
          NullVisitor visitor;
          (void)bag::cdr::Decode(*it->second, m.data, visitor);
        }
        return true;
      },
      sink);
}

void FuzzCdr(const std::uint8_t* data, std::size_t size) {
  using namespace zmpkit;
  const auto* text = reinterpret_cast<const char*>(data);
  const auto* nul = static_cast<const char*>(std::memchr(text, '\0', size));
  if (!nul) return;
  CountingSink sink;
  const auto definition = bag::ros2::ParseRos2Msg("fuzz_msgs/msg/Root", std::string_view(text, nul - text), "fuzz", sink);
  if (!definition) return;
  const std::size_t offset = static_cast<std::size_t>(nul - text) + 1;
  NullVisitor visitor;
  (void)bag::cdr::Decode(*definition, {reinterpret_cast<const std::byte*>(data) + offset, size - offset}, visitor);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (std::string_view(ZMPKIT_FUZZ_BAG) == "mcap") {
    FuzzMcap(data, size);
  } else {
    FuzzCdr(data, size);
  }
  return 0;
}
