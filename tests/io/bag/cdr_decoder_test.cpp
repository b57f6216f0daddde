// The CDR decoder: hand-built byte strings for the alignment rules and both byte orders (every
// offset written out below), messages cut short, absurd counts; then the real messages of the
// rosbag2 sample bags against what rosbag2's own tests and the schemas' defaults say they hold.

#include <charconv>
#include <cmath>
#include <cstring>
#include <map>

#include <gtest/gtest.h>

#include "io/bag/cdr_decoder.h"
#include "io/bag/mcap_bag.h"
#include "io/bag/ros2msg.h"
#include "support/diagnostics_text.h"
#include "support/test_paths.h"

namespace zmpkit::bag::cdr {
namespace {

using Buffer = std::vector<std::byte>;

ros2::MessageDefinition Define(const std::string& text, const std::string& type = "pkg/msg/T") {
  CollectingSink sink;
  auto definition = ros2::ParseRos2Msg(type, text, "test", sink);
  EXPECT_TRUE(definition) << testing::AllDiagnostics(sink);
  return definition.value_or(ros2::MessageDefinition{});
}

// Bytes put at explicit offsets (after the 4-byte header), in either byte order.
class Bytes {
 public:
  Bytes(std::uint8_t kind, std::size_t body) : bytes_(4 + body), big_(kind % 2 == 0) { bytes_[1] = std::byte{kind}; }
  template <typename T>
  Bytes& At(std::size_t offset, T value) {
    unsigned char raw[sizeof(T)];
    std::memcpy(raw, &value, sizeof(T));
    for (std::size_t k = 0; k < sizeof(T); ++k) bytes_[4 + offset + k] = std::byte{raw[big_ ? sizeof(T) - 1 - k : k]};
    return *this;
  }
  Bytes& Text(std::size_t offset, const std::string& text) {
    for (std::size_t k = 0; k < text.size(); ++k) bytes_[4 + offset + k] = static_cast<std::byte>(text[k]);
    return *this;
  }
  const Buffer& get() const { return bytes_; }

 private:
  Buffer bytes_;
  bool big_;
};

const char* kAligned = "uint8 a\nfloat64 b\nint16 c\nstring s\nuint32[] seq\nfloat32[2] f\nint64 big\n";

// XCDR1 (CDR_LE 0x01 / CDR_BE 0x00): each primitive aligned to its size, up to 8.
Bytes Xcdr1(std::uint8_t kind) {
  Bytes b(kind, 56);
  b.At<std::uint8_t>(0, 0x11)                       // a; 1..7 padding to 8
      .At<double>(8, -2.5)                          // b
      .At<std::int16_t>(16, -300)                   // c; 18..19 padding to 4
      .At<std::uint32_t>(20, 3).Text(24, std::string("hi\0", 3))  // s: length counts the NUL; 27 padding
      .At<std::uint32_t>(28, 2).At<std::uint32_t>(32, 7).At<std::uint32_t>(36, 4000000000u)  // seq
      .At<float>(40, 1.5f).At<float>(44, -0.25f)    // f (fixed: no count)
      .At<std::int64_t>(48, -9007199254740993LL);   // big (2^53 + 1, negative): already 8-aligned
  return b;
}

class Recorder final : public Visitor {
 public:
  void Value(std::string_view path, const Scalar& value) override { values[std::string(path)] = value; }
  void Text(std::string_view path, std::string_view text) override { texts[std::string(path)] = std::string(text); }
  std::map<std::string, Scalar> values;
  std::map<std::string, std::string> texts;
};

void ExpectAlignedValues(const Recorder& r) {
  EXPECT_EQ(r.values.at("a").u, 0x11u);
  EXPECT_EQ(r.values.at("b").f, -2.5);
  EXPECT_EQ(r.values.at("c").i, -300);
  EXPECT_EQ(r.texts.at("s"), "hi");
  EXPECT_EQ(r.values.at("seq[0]").u, 7u);
  EXPECT_EQ(r.values.at("seq[1]").u, 4000000000u);
  EXPECT_EQ(r.values.count("seq[2]"), 0u);
  EXPECT_EQ(r.values.at("f[0]").f, 1.5);
  EXPECT_EQ(r.values.at("f[1]").f, -0.25);
  EXPECT_EQ(r.values.at("big").i, -9007199254740993LL) << "64-bit integers are kept exact";
}

TEST(CdrDecoder, Xcdr1AlignmentInBothByteOrders) {
  const auto definition = Define(kAligned);
  for (std::uint8_t kind : {0x01, 0x00}) {
    SCOPED_TRACE(kind == 1 ? "CDR_LE" : "CDR_BE");
    Recorder r;
    const DecodeResult result = Decode(definition, Xcdr1(kind).get(), r);
    ASSERT_TRUE(result.ok()) << result.error;
    EXPECT_EQ(result.trailing_bytes, 0u);
    ExpectAlignedValues(r);
  }
}

TEST(CdrDecoder, PlainXcdr2AlignsEightByteValuesToFour) {
  const auto definition = Define(kAligned);
  for (std::uint8_t kind : {0x07, 0x06}) {
    Bytes b(kind, 52);
    b.At<std::uint8_t>(0, 0x11).At<double>(4, -2.5).At<std::int16_t>(12, -300)
        .At<std::uint32_t>(16, 3).Text(20, std::string("hi\0", 3))
        .At<std::uint32_t>(24, 2).At<std::uint32_t>(28, 7).At<std::uint32_t>(32, 4000000000u)
        .At<float>(36, 1.5f).At<float>(40, -0.25f).At<std::int64_t>(44, -9007199254740993LL);
    Recorder r;
    const DecodeResult result = Decode(definition, b.get(), r);
    ASSERT_TRUE(result.ok()) << result.error;
    ExpectAlignedValues(r);
  }
}

TEST(CdrDecoder, NestedTypesGiveDottedPaths) {
  // geometry_msgs/WrenchStamped as rosbag2 stores its schema (common_interfaces' definitions).
  const auto definition = Define(
      "std_msgs/Header header\nWrench wrench\n"
      "================================================================================\n"
      "MSG: std_msgs/Header\nbuiltin_interfaces/Time stamp\nstring frame_id\n"
      "================================================================================\n"
      "MSG: builtin_interfaces/Time\nint32 sec\nuint32 nanosec\n"
      "================================================================================\n"
      "MSG: geometry_msgs/Wrench\nVector3 force\nVector3 torque\n"
      "================================================================================\n"
      "MSG: geometry_msgs/Vector3\nfloat64 x\nfloat64 y\nfloat64 z\n",
      "geometry_msgs/msg/WrenchStamped");
  Bytes b(0x01, 72);
  b.At<std::int32_t>(0, 12).At<std::uint32_t>(4, 500000000u)  // stamp
      .At<std::uint32_t>(8, 8).Text(12, std::string("lfoot_s\0", 8))  // frame_id, ends at 20; pad to 24
      .At<double>(24, 1.0).At<double>(32, -2.0).At<double>(40, 300.5)  // force
      .At<double>(48, 0.25).At<double>(56, -0.5).At<double>(64, 0.0);  // torque
  FlatMessage flat;
  const DecodeResult result = Flatten(definition, b.get(), flat);
  ASSERT_TRUE(result.ok()) << result.error;
  EXPECT_EQ(flat.Number("header.stamp.sec"), 12.0);
  EXPECT_EQ(flat.Number("header.stamp.nanosec"), 5e8);
  EXPECT_EQ(flat.TextOf("header.frame_id"), "lfoot_s");
  EXPECT_EQ(flat.Number("wrench.force.z"), 300.5);
  EXPECT_EQ(flat.Number("wrench.torque.y"), -0.5);
  EXPECT_EQ(flat.numbers.size(), 8u);
}

TEST(CdrDecoder, EveryCutOfAMessageIsAnErrorNamingTheField) {
  const auto definition = Define(kAligned);
  const Buffer whole = Xcdr1(0x01).get();
  for (std::size_t cut = 0; cut < whole.size(); ++cut) {
    SCOPED_TRACE(cut);
    Recorder r;
    const DecodeResult result = Decode(definition, std::span(whole).first(cut), r);
    ASSERT_FALSE(result.ok());
    if (cut >= 4) {
      EXPECT_NE(result.error.find("shorter than its definition"), std::string::npos) << result.error;
      EXPECT_NE(result.error.find("field "), std::string::npos) << result.error;
    }
  }
  Recorder r;
  const DecodeResult cut_in_seq = Decode(definition, std::span(whole).first(4 + 34), r);
  EXPECT_NE(cut_in_seq.error.find("field seq: 2 elements need at least 8 bytes, 2 are left at offset 32"), std::string::npos)
      << cut_in_seq.error;
  const DecodeResult cut_in_big = Decode(definition, std::span(whole).first(4 + 52), r);
  EXPECT_NE(cut_in_big.error.find("field big: 8 bytes at offset 48 run past"), std::string::npos) << cut_in_big.error;
}

TEST(CdrDecoder, AbsurdCountsBoundsAndValuesAreRefused) {
  {
    Bytes b(0x01, 8);
    b.At<std::uint32_t>(0, 0xFFFFFFFFu);
    Recorder r;
    const DecodeResult result = Decode(Define("float64[] x\n"), b.get(), r);
    EXPECT_NE(result.error.find("4294967295 elements need at least"), std::string::npos) << result.error;
    EXPECT_TRUE(r.values.empty());
  }
  {
    Bytes b(0x01, 16);
    b.At<std::uint32_t>(0, 3);
    Recorder r;
    EXPECT_NE(Decode(Define("uint8[<=2] x\n"), b.get(), r).error.find("a sequence of 3 elements, its definition allows at most 2"),
              std::string::npos);
  }
  {
    Bytes b(0x01, 12);
    b.At<std::uint32_t>(0, 6).Text(4, std::string("abcde\0", 6));
    Recorder r;
    EXPECT_NE(Decode(Define("string<=4 x\n"), b.get(), r).error.find("a string of 5 characters"), std::string::npos);
  }
  {
    Bytes b(0x01, 4);
    b.At<std::uint8_t>(0, 2);
    Recorder r;
    EXPECT_NE(Decode(Define("bool x\n"), b.get(), r).error.find("a bool of value 2"), std::string::npos);
  }
  {
    Recorder r;
    Buffer pl = Bytes(0x03, 4).get();
    EXPECT_NE(Decode(Define("int32 x\n"), pl, r).error.find("PL_CDR_LE is not decoded"), std::string::npos);
    const Buffer tiny(2);
    EXPECT_NE(Decode(Define("int32 x\n"), tiny, r).error.find("no 4-byte CDR encapsulation header"), std::string::npos);
  }
}

TEST(CdrDecoder, TrailingBytesAreCounted) {
  Bytes b(0x01, 12);
  b.At<std::int32_t>(0, 5);
  Recorder r;
  const DecodeResult result = Decode(Define("int32 x\n"), b.get(), r);
  ASSERT_TRUE(result.ok()) << result.error;
  EXPECT_EQ(result.trailing_bytes, 8u);
}

// --- the rosbag2 sample bags ---

struct TopicMessages {
  ros2::MessageDefinition definition;
  std::vector<FlatMessage> messages;
  std::vector<std::uint64_t> log_times;
};

std::map<std::string, TopicMessages> DecodeBag(const std::filesystem::path& file) {
  std::map<std::string, TopicMessages> topics;
  CollectingSink sink;
  auto bag = OpenMcapBag(file, {}, sink);
  EXPECT_TRUE(bag) << testing::AllDiagnostics(sink);
  if (!bag) return topics;
  bag->ReadMessages(
      [&](const BagMessage& m) {
        const BagTopic& topic = bag->topics()[m.topic];
        TopicMessages& t = topics[topic.name];
        if (t.messages.empty()) {
          auto definition = ros2::ParseRos2Msg(topic.type, topic.definition, file.string(), sink);
          EXPECT_TRUE(definition) << testing::AllDiagnostics(sink);
          if (!definition) return false;
          t.definition = *definition;
        }
        FlatMessage flat;
        const DecodeResult result = Flatten(t.definition, m.data, flat);
        EXPECT_TRUE(result.ok()) << topic.name << ": " << result.error;
        EXPECT_LT(result.trailing_bytes, 4u) << topic.name;
        t.messages.push_back(std::move(flat));
        t.log_times.push_back(m.log_time_ns);
        return true;
      },
      sink);
  EXPECT_FALSE(sink.has_errors()) << testing::AllDiagnostics(sink);
  return topics;
}

// "[0, 127, -128]" -> numbers; "true"/"false" as 1/0.
std::vector<double> DefaultList(std::string text) {
  std::vector<double> values;
  if (text.front() == '[') text = text.substr(1, text.size() - 2);
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find(',', start);
    if (end == std::string::npos) end = text.size();
    std::string item = text.substr(start, end - start);
    item.erase(0, item.find_first_not_of(' '));
    if (item == "true" || item == "false") {
      values.push_back(item == "true" ? 1.0 : 0.0);
    } else {
      values.push_back(std::stod(item));
    }
    start = end + 1;
  }
  return values;
}

TEST(CdrDecoder, CdrTestBagHoldsWhatRosbag2sPlayTestChecksAndTheSchemasDefaults) {
  ZMPKIT_SHARED_DATA_OR_SKIP(file, "rosbag2-samples/mcap/cdr_test/cdr_test_0.mcap");
  auto topics = DecodeBag(file);
  // rosbag2_tests' test_rosbag2_play_end_to_end: every BasicTypes has int32_value 123; every
  // Arrays has bool_values {true, false, true} and string_values "Complex Hello1..3".
  ASSERT_EQ(topics["/test_topic"].messages.size(), 3u);
  for (const FlatMessage& m : topics["/test_topic"].messages) {
    EXPECT_EQ(m.Number("int32_value"), 123.0);
    EXPECT_EQ(m.numbers.size(), 13u);
  }
  const TopicMessages& arrays = topics["/array_topic"];
  ASSERT_EQ(arrays.messages.size(), 4u);
  for (const FlatMessage& m : arrays.messages) {
    EXPECT_EQ(m.Number("bool_values[0]"), 1.0);
    EXPECT_EQ(m.Number("bool_values[1]"), 0.0);
    EXPECT_EQ(m.Number("bool_values[2]"), 1.0);
    EXPECT_EQ(m.TextOf("string_values[0]"), "Complex Hello1");
    EXPECT_EQ(m.TextOf("string_values[2]"), "Complex Hello3");
    EXPECT_EQ(m.TextOf("string_values_default[1]"), "max value");
    EXPECT_EQ(m.Number("alignment_check"), 0.0);
    // Every *_default array holds the defaults its schema line writes, and each of the three
    // Defaults messages the defaults of the Defaults section: the message was built with them.
    int checked = 0;
    for (const ros2::Field& field : arrays.definition.root().fields) {
      if (field.default_value.empty() || field.type.primitive == ros2::Primitive::kString) continue;
      const std::vector<double> expected = DefaultList(field.default_value);
      for (std::size_t k = 0; k < expected.size(); ++k, ++checked) {
        const std::string path = field.name + "[" + std::to_string(k) + "]";
        ASSERT_TRUE(m.Number(path)) << path;
        EXPECT_DOUBLE_EQ(*m.Number(path), field.type.primitive == ros2::Primitive::kFloat32
                                               ? static_cast<double>(static_cast<float>(expected[k]))
                                               : expected[k]) << path;
      }
    }
    EXPECT_EQ(checked, 13 * 3);
    const ros2::Field* defaults = nullptr;
    for (const ros2::Field& field : arrays.definition.root().fields) {
      if (field.name == "defaults_values") defaults = &field;
    }
    ASSERT_NE(defaults, nullptr);
    for (const ros2::Field& field : arrays.definition.types[defaults->type.nested_index].fields) {
      for (int k = 0; k < 3; ++k) {
        const std::string path = "defaults_values[" + std::to_string(k) + "]." + field.name;
        ASSERT_TRUE(m.Number(path)) << path;
        EXPECT_DOUBLE_EQ(*m.Number(path), DefaultList(field.default_value).at(0)) << path;
      }
    }
  }
}

TEST(CdrDecoder, TalkerBagStringsAndRosoutLogs) {
  ZMPKIT_SHARED_DATA_OR_SKIP(file, "rosbag2-samples/mcap/talker/talker.mcap");
  auto topics = DecodeBag(file);
  const TopicMessages& chatter = topics["/topic"];
  ASSERT_EQ(chatter.messages.size(), 10u);
  for (std::size_t i = 0; i < 10; ++i) EXPECT_EQ(chatter.messages[i].TextOf("data"), "Hello, world! " + std::to_string(i));
  // Each /rosout Log is the publisher's "Publishing: '<what it sent>'", at level INFO (20), stamped
  // when it was logged: its header stamp within 10 ms of the bag's log time.
  const TopicMessages& rosout = topics["/rosout"];
  ASSERT_EQ(rosout.messages.size(), 10u);
  for (std::size_t i = 0; i < 10; ++i) {
    const FlatMessage& log = rosout.messages[i];
    EXPECT_EQ(log.TextOf("msg"), "Publishing: 'Hello, world! " + std::to_string(i) + "'");
    EXPECT_EQ(log.Number("level"), 20.0);
    const double stamp = *log.Number("stamp.sec") + *log.Number("stamp.nanosec") * 1e-9;
    EXPECT_NEAR(stamp, static_cast<double>(rosout.log_times[i]) * 1e-9, 0.01);
  }
}

TEST(CdrDecoder, EveryWbagMessageDecodes) {
  ZMPKIT_SHARED_DATA_OR_SKIP(folder, "rosbag2-samples/mcap/wbag");
  std::size_t decoded = 0;
  for (int part = 0; part < 5; ++part) {
    for (const auto& [name, topic] : DecodeBag(folder / ("wbag_" + std::to_string(part) + ".mcap"))) {
      for (const FlatMessage& m : topic.messages) {
        const auto data = m.TextOf("data");
        ASSERT_TRUE(data) << name;
        EXPECT_EQ(data->rfind("Hello, world! ", 0), 0u) << *data;
        ++decoded;
      }
    }
  }
  EXPECT_EQ(decoded, 6074u);
}

}  // namespace
}  // namespace zmpkit::bag::cdr
