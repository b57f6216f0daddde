// The ros2msg parser on the real schemas rosbag2 wrote (test_msgs/Arrays with its nested
// BasicTypes, Constants and Defaults sections) and on hand-written definitions for what those lack:
// bounded sequences and strings, Header, bare names in a package, constants, and broken texts.

#include <gtest/gtest.h>

#include "io/bag/mcap_bag.h"
#include "io/bag/ros2msg.h"
#include "support/diagnostics_text.h"
#include "support/test_paths.h"

namespace zmpkit::bag::ros2 {
namespace {

const Field* FindField(const MessageType& type, const std::string& name) {
  for (const Field& field : type.fields) {
    if (field.name == name) return &field;
  }
  return nullptr;
}

std::string SchemaOf(const std::filesystem::path& file, const std::string& topic_name) {
  CollectingSink sink;
  auto bag = OpenMcapBag(file, {}, sink);
  for (const BagTopic& topic : bag->topics()) {
    if (topic.name == topic_name) return topic.definition;
  }
  return {};
}

TEST(Ros2Msg, RealArraysSchemaWithThreeNestedSections) {
  ZMPKIT_SHARED_DATA_OR_SKIP(file, "rosbag2-samples/mcap/cdr_test/cdr_test_0.mcap");
  const std::string text = SchemaOf(file, "/array_topic");
  ASSERT_FALSE(text.empty());
  CollectingSink sink;
  const auto definition = ParseRos2Msg("test_msgs/msg/Arrays", text, "cdr_test_0.mcap", sink);
  ASSERT_TRUE(definition) << testing::AllDiagnostics(sink);
  ASSERT_EQ(definition->types.size(), 4u);
  EXPECT_EQ(definition->root().name, "test_msgs/Arrays");
  // 14 arrays of builtins, 3 of messages, the 14 builtin ones again with defaults, alignment_check
  EXPECT_EQ(definition->root().fields.size(), 32u);
  const Field* strings = FindField(definition->root(), "string_values");
  ASSERT_NE(strings, nullptr);
  EXPECT_EQ(strings->type.primitive, Primitive::kString);
  EXPECT_EQ(strings->type.array, FieldType::Array::kFixed);
  EXPECT_EQ(strings->type.array_size, 3u);
  const Field* basic = FindField(definition->root(), "basic_types_values");
  ASSERT_NE(basic, nullptr);
  EXPECT_EQ(basic->type.primitive, Primitive::kNested);
  EXPECT_EQ(definition->types[basic->type.nested_index].name, "test_msgs/BasicTypes");
  EXPECT_EQ(definition->types[basic->type.nested_index].fields.size(), 13u);
  const Field* constants = FindField(definition->root(), "constants_values");
  ASSERT_NE(constants, nullptr);
  const MessageType& constants_type = definition->types[constants->type.nested_index];
  EXPECT_TRUE(constants_type.fields.empty());
  ASSERT_EQ(constants_type.constants.size(), 13u);
  EXPECT_EQ(constants_type.constants[5].name, "INT8_CONST");
  EXPECT_EQ(constants_type.constants[5].value, "-50");
  const Field* defaults = FindField(definition->root(), "int64_values_default");
  ASSERT_NE(defaults, nullptr);
  EXPECT_EQ(defaults->default_value, "[0, 9223372036854775807, -9223372036854775808]");
  EXPECT_EQ(FindField(definition->root(), "alignment_check")->type.primitive, Primitive::kInt32);
}

TEST(Ros2Msg, HandWrittenDefinitionWithEveryKindOfField) {
  const std::string text =
      "# a controller's own message\n"
      "Header header\n"
      "string<=8 mode  # bounded string\n"
      "float64[3] p_WZmp\n"
      "float64[<=4] contact_forces\n"
      "Contact[] contacts\n"
      "geometry_msgs/Vector3 offset\n"
      "uint8 LEFT=1\n"
      "string GREETING=hello # not a comment\n"
      "int32 count 7\n"
      "================================================================================\n"
      "MSG: my_msgs/Contact\n"
      "string name\n"
      "bool[2] flags\n"
      "================================================================================\n"
      "MSG: std_msgs/Header\n"
      "builtin_interfaces/Time stamp\n"
      "string frame_id\n"
      "================================================================================\n"
      "MSG: geometry_msgs/Vector3\n"
      "float64 x\nfloat64 y\nfloat64 z\n";
  CollectingSink sink;
  const auto definition = ParseRos2Msg("my_msgs/msg/Walk", text, "walk.mcap", sink);
  ASSERT_TRUE(definition) << testing::AllDiagnostics(sink);
  const MessageType& root = definition->root();
  ASSERT_EQ(root.fields.size(), 7u);
  EXPECT_EQ(root.fields[1].type.primitive, Primitive::kString);
  EXPECT_EQ(root.fields[1].type.string_bound, 8u);
  EXPECT_EQ(root.fields[1].line, 3);
  EXPECT_EQ(root.fields[3].type.array, FieldType::Array::kBounded);
  EXPECT_EQ(root.fields[3].type.array_size, 4u);
  EXPECT_EQ(root.fields[4].type.array, FieldType::Array::kUnbounded);
  EXPECT_EQ(definition->types[root.fields[4].type.nested_index].name, "my_msgs/Contact") << "a bare name is in the section's package";
  EXPECT_EQ(definition->types[root.fields[0].type.nested_index].name, "std_msgs/Header");
  const MessageType& header = definition->types[root.fields[0].type.nested_index];
  EXPECT_EQ(definition->types[header.fields[0].type.nested_index].name, "builtin_interfaces/Time")
      << "Time is known without a section";
  EXPECT_EQ(definition->types[header.fields[0].type.nested_index].fields.size(), 2u);
  ASSERT_EQ(root.constants.size(), 2u);
  EXPECT_EQ(root.constants[0].value, "1");
  EXPECT_EQ(root.constants[1].value, "hello # not a comment");
  EXPECT_EQ(root.fields[6].default_value, "7");
}

TEST(Ros2Msg, BrokenDefinitionsNameTheLine) {
  struct Case {
    std::string text, fragment;
  };
  const Case cases[] = {
      {"int32 a\nFoo b\n", "line 2: type pkg/Foo is not defined in the schema"},
      {"float64[3 x\n", "line 1: type \"float64[3\": an array's ']' is missing"},
      {"float64[x] y\n", "line 1: type \"float64[x]\": bad array size"},
      {"int32\n", "line 1: \"int32\": expected a type and a name"},
      {"int32 3x\n", "line 1: \"3x\" is not a field name"},
      {"int32 a\n====\nint32 b\n", "line 3: \"int32 b\" after a line of '=': expected \"MSG: package/Type\""},
      {"Node child\n===\nMSG: pkg/Node\nNode next\n", "type pkg/Node contains itself"},
      {"int32<=3 a\n", "only strings take a bound"},
      {"int32[] A=1\n", "constants are of a builtin type"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.text);
    CollectingSink sink;
    EXPECT_FALSE(ParseRos2Msg("pkg/msg/Root", c.text, "bad.mcap", sink));
    EXPECT_TRUE(testing::HasDiagnostic(sink, Severity::kError, c.fragment)) << testing::AllDiagnostics(sink);
    ASSERT_FALSE(sink.diagnostics().empty());
    EXPECT_EQ(sink.diagnostics()[0].path, "bad.mcap");
  }
}

}  // namespace
}  // namespace zmpkit::bag::ros2
