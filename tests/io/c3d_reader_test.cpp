// The C3D binary reader on small files written by the test (c3d_writer.h): the three processor
// formats and both storages decode to the same numbers; VAX F-floats against values from the VAX
// format's definition; analog OFFSET/SCALE/GEN_SCALE; a Y-up lab turned to Z-up; events; and
// corrupt or truncated files, each refused with the byte offset and what was expected.

#include <cmath>
#include <fstream>

#include <gtest/gtest.h>

#include "io/c3d/bytes.h"
#include "io/c3d/c3d_file.h"
#include "io/c3d_writer.h"
#include "io/io_test_util.h"
#include "zmpkit/io/importer.h"

namespace zmpkit {
namespace {

using testing::C3dProcessor;
using testing::C3dTestFile;
using testing::C3dTestParam;

// 2 points, 3 frames at 100 Hz; 2 analog channels, 2 samples per frame.
C3dTestFile SmallFile(C3dProcessor processor, bool real) {
  C3dTestFile f;
  f.processor = processor;
  f.real = real;
  f.scale = 0.1;
  f.points = 2, f.frames = 3, f.channels = 2, f.samples_per_frame = 2;
  for (std::size_t k = 0; k < f.frames; ++k) {
    for (std::size_t p = 0; p < f.points; ++p) {
      for (std::size_t c = 0; c < 3; ++c) f.xyz.push_back(100.0 * static_cast<double>(p + 1) + 10.0 * static_cast<double>(c) + static_cast<double>(k));
      f.residual.push_back(k == 1 && p == 1 ? -1.0 : 2.0);  // one invalid sample
    }
    for (std::size_t j = 0; j < 4; ++j) f.analog.push_back(2048.0 + 10.0 * static_cast<double>(k * 4 + j));
  }
  f.params = {
      {"POINT", "LABELS", -1, {4, 2}, {}, {"LHEE", "RHEE"}},
      {"ANALOG", "LABELS", -1, {3, 2}, {}, {"FZ1", "EMG"}},
      {"ANALOG", "UNITS", -1, {1, 2}, {}, {"N", "V"}},
      {"ANALOG", "SCALE", 4, {2}, {0.5, -2.0}, {}},
      {"ANALOG", "OFFSET", 2, {2}, {2048, 2000}, {}},
      {"ANALOG", "GEN_SCALE", 4, {}, {0.25}, {}},
  };
  return f;
}

std::filesystem::path Write(const std::filesystem::path& dir, const std::string& name, const std::vector<std::uint8_t>& b) {
  const std::filesystem::path path = dir / name;
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
  return path;
}

TEST(C3dReader, VaxFloatsFromTheFormatsDefinition) {
  // VAX F: sign, 8-bit exponent (bias 128), 23-bit fraction 0.1f; stored as two little-endian words.
  const std::uint8_t one[4] = {0x80, 0x40, 0x00, 0x00};        // 1.0: exponent 129, fraction 0
  const std::uint8_t minus_half[4] = {0x00, 0xC0, 0x00, 0x00};  // -0.5: sign, exponent 128
  const std::uint8_t three[4] = {0x40, 0x41, 0x00, 0x00};       // 3.0 = 0.11b x 2^2: exponent 130, fraction .1
  const std::uint8_t zero[4] = {0, 0, 0, 0};
  const std::uint8_t reserved[4] = {0x00, 0x80, 0x00, 0x00};    // sign set, exponent 0
  EXPECT_EQ(io::c3d::VaxToFloat(one), 1.0f);
  EXPECT_EQ(io::c3d::VaxToFloat(minus_half), -0.5f);
  EXPECT_EQ(io::c3d::VaxToFloat(three), 3.0f);
  EXPECT_EQ(io::c3d::VaxToFloat(zero), 0.0f);
  EXPECT_TRUE(std::isnan(io::c3d::VaxToFloat(reserved)));
}

TEST(C3dReader, ThreeProcessorsAndTwoStoragesDecodeTheSameNumbers) {
  for (C3dProcessor processor : {C3dProcessor::kIntel, C3dProcessor::kDec, C3dProcessor::kSgi}) {
    for (bool real : {false, true}) {
      SCOPED_TRACE(::testing::Message() << "processor " << static_cast<int>(processor) << (real ? " real" : " int"));
      const io::c3d::C3dFile f = io::c3d::DecodeC3d(WriteC3d(SmallFile(processor, real)));
      EXPECT_EQ(static_cast<int>(f.processor), static_cast<int>(processor));
      EXPECT_EQ(f.real, real);
      EXPECT_DOUBLE_EQ(f.point_rate_hz, 100.0);
      ASSERT_EQ(f.frames, 3u);
      ASSERT_EQ(f.points.rows(), 6);
      EXPECT_EQ(f.point_labels, (std::vector<std::string>{"LHEE", "RHEE"}));
      // Point 2, frame 3: (200, 210, 220) + 2 mm; 0.1 mm steps store it exactly as int16.
      EXPECT_NEAR(f.points(3, 2), 202.0, 1e-4);
      EXPECT_NEAR(f.points(5, 2), 222.0, 1e-4);
      EXPECT_TRUE(std::isnan(f.points(3, 1)));  // the invalid sample
      EXPECT_EQ(f.invalid_point_samples, 1u);
      ASSERT_EQ(f.analog.rows(), 2);
      ASSERT_EQ(f.analog.cols(), 6);
      // (raw - OFFSET) x SCALE x GEN_SCALE; frame 2, second sample: raws 2048 + 10 x (6, 7).
      EXPECT_DOUBLE_EQ(f.analog(0, 3), (2108.0 - 2048.0) * 0.5 * 0.25);
      EXPECT_DOUBLE_EQ(f.analog(1, 3), (2118.0 - 2000.0) * -2.0 * 0.25);
      EXPECT_EQ(f.analog_units, (std::vector<std::string>{"N", "V"}));
    }
  }
}

TEST(C3dReader, ImportsPointsOntoTheAnalogTimeBaseAndKeepsEvents) {
  C3dTestFile spec = SmallFile(C3dProcessor::kIntel, false);
  spec.params.push_back({"EVENT", "USED", 2, {}, {2}, {}});
  spec.params.push_back({"EVENT", "CONTEXTS", -1, {5, 2}, {}, {"Left", "Right"}});
  spec.params.push_back({"EVENT", "LABELS", -1, {11, 2}, {}, {"Foot Strike", "Foot Off"}});
  spec.params.push_back({"EVENT", "TIMES", 4, {2, 2}, {0, 0.01, 0, 0.025}, {}});
  const std::filesystem::path dir = testing::FreshDir();
  CollectingSink sink;
  std::optional<ImportedTrial> t = ImportTrial(Write(dir, "walk.c3d", WriteC3d(spec)), ImportOptions{}, sink);
  ASSERT_TRUE(t) << testing::AllText(sink);
  EXPECT_EQ(t->report.format, "c3d");
  ASSERT_EQ(t->trial.size(), 6u);  // 3 frames x 2 analog samples at 200 Hz
  EXPECT_NEAR(t->trial.time().t[1], 0.005, 1e-12);
  const Channel* lhee = t->trial.Find(Role::kOther, "marker:LHEE");
  ASSERT_NE(lhee, nullptr);
  // Halfway between frames 1 and 2: x = 100.5 mm, linear.
  EXPECT_NEAR(lhee->series.value(0, 1), 0.1005, 1e-7);  // the scale is a float: 0.1 to 7 digits
  EXPECT_FALSE(lhee->series.valid(0, 5));  // after the last frame: not made up
  const std::string report = DescribeReport(t->report);
  EXPECT_NE(report.find("event: Left Foot Strike at t = 0.0100 s"), std::string::npos) << report;
  EXPECT_NE(report.find("event: Right Foot Off at t = 0.0250 s"), std::string::npos) << report;
}

TEST(C3dReader, YUpLabIsTurnedToZUpWithANote) {
  C3dTestFile spec = SmallFile(C3dProcessor::kIntel, false);
  spec.params.push_back({"POINT", "Y_SCREEN", -1, {2}, {}, {"+Y"}});
  const std::filesystem::path dir = testing::FreshDir();
  CollectingSink sink;
  std::optional<ImportedTrial> t = ImportTrial(Write(dir, "yup.c3d", WriteC3d(spec)), ImportOptions{}, sink);
  ASSERT_TRUE(t) << testing::AllText(sink);
  const Channel* lhee = t->trial.Find(Role::kOther, "marker:LHEE");
  ASSERT_NE(lhee, nullptr);
  // File (x, y, z) = (100, 110, 120) mm with y up -> zmpkit (x, -z, y).
  EXPECT_NEAR(lhee->series.value(0, 0), 0.100, 1e-7);
  EXPECT_NEAR(lhee->series.value(1, 0), -0.120, 1e-7);
  EXPECT_NEAR(lhee->series.value(2, 0), 0.110, 1e-7);
  EXPECT_NE(DescribeReport(t->report).find("+Y is up"), std::string::npos);
}

TEST(C3dReader, APlateInTheXzPlaneMeansAYUpLabAndItsForceEndsUpAlongZ) {
  C3dTestFile f;
  f.points = 0, f.frames = 2, f.channels = 6, f.samples_per_frame = 1;
  // Fx Fy Fz Mx My Mz = 0 0 500 N, 0 0 0: a push along the plate's normal at its centre.
  f.analog = {0, 0, 500, 0, 0, 0, 0, 0, 500, 0, 0, 0};
  f.params = {{"ANALOG", "SCALE", 4, {6}, {1, 1, 1, 1, 1, 1}, {}},
              {"ANALOG", "OFFSET", 2, {6}, {0, 0, 0, 0, 0, 0}, {}},
              {"ANALOG", "GEN_SCALE", 4, {}, {1}, {}},
              {"ANALOG", "UNITS", -1, {3, 6}, {}, {"N", "N", "N", "Nmm", "Nmm", "Nmm"}},
              {"FORCE_PLATFORM", "USED", 2, {}, {1}, {}},
              {"FORCE_PLATFORM", "TYPE", 2, {1}, {2}, {}},
              // the floor is the file's x-z plane: plate x = +x, plate y = -z, plate z = x × y = +y (up)
              {"FORCE_PLATFORM", "CORNERS", 4, {3, 4, 1}, {400, 0, 0, 0, 0, 0, 0, 0, 600, 400, 0, 600}, {}},
              {"FORCE_PLATFORM", "ORIGIN", 4, {3, 1}, {0, 0, 0}, {}},
              {"FORCE_PLATFORM", "CHANNEL", 2, {6, 1}, {1, 2, 3, 4, 5, 6}, {}}};
  const std::filesystem::path dir = testing::FreshDir();
  CollectingSink sink;
  std::optional<ImportedTrial> t = ImportTrial(Write(dir, "yup_plate.c3d", WriteC3d(f)), ImportOptions{}, sink);
  ASSERT_TRUE(t) << testing::AllText(sink);
  EXPECT_NE(DescribeReport(t->report).find("the first force plate lies in the x-z plane"), std::string::npos);
  const Channel* force = t->trial.Find(Role::kFootForce, "plate1");
  const Channel* cop = t->trial.Find(Role::kOther, "plate1_cop");
  ASSERT_TRUE(force && cop);
  EXPECT_NEAR(force->series.value(2, 0), 500.0, 1e-9);
  EXPECT_NEAR(force->series.value(0, 0), 0.0, 1e-9);
  EXPECT_NEAR(force->series.value(1, 0), 0.0, 1e-9);
  // The centre (200, 0, 300) mm in the file -> (0.2, -0.3, 0) m in zmpkit's Z-up frame.
  EXPECT_NEAR(cop->series.value(0, 0), 0.2, 1e-9);
  EXPECT_NEAR(cop->series.value(1, 0), -0.3, 1e-9);
  EXPECT_NEAR(cop->series.value(2, 0), 0.0, 1e-9);
  EXPECT_EQ(sink.warning_count(), 0u) << testing::AllText(sink);
}

TEST(C3dReader, ProbeTakesC3dHeadsAndLeavesTextThatHappensToHaveAPSecond) {
  const Importer* c3d = BuiltinImporters().Find("c3d");
  ASSERT_NE(c3d, nullptr);
  const std::vector<std::uint8_t> file = WriteC3d(SmallFile(C3dProcessor::kSgi, false));
  const std::span<const std::byte> head(reinterpret_cast<const std::byte*>(file.data()), std::min<std::size_t>(file.size(), kProbeBytes));
  EXPECT_EQ(c3d->Probe(head), 95);
  const std::string text = "XPos,YPos,ZPos\n1,2,3\n";  // 'P' second, as a C3D key byte
  EXPECT_EQ(c3d->Probe(std::as_bytes(std::span(text.data(), text.size()))), 0);
}

TEST(C3dReader, UnusablePlatesAreLeftOutWithAWarningAndTheRestIsRead) {
  // Plate 1 of TYPE 7 (unknown), plate 2 naming analog channel 9 of 2: both left out, said so.
  C3dTestFile spec = SmallFile(C3dProcessor::kDec, true);
  spec.params.push_back({"FORCE_PLATFORM", "USED", 2, {}, {2}, {}});
  spec.params.push_back({"FORCE_PLATFORM", "TYPE", 2, {2}, {7, 2}, {}});
  spec.params.push_back({"FORCE_PLATFORM", "CORNERS", 4, {3, 4, 2}, std::vector<double>(24, 0.0), {}});
  spec.params.push_back({"FORCE_PLATFORM", "ORIGIN", 4, {3, 2}, std::vector<double>(6, 0.0), {}});
  spec.params.push_back({"FORCE_PLATFORM", "CHANNEL", 2, {6, 2}, {1, 2, 1, 2, 1, 2, 1, 2, 9, 2, 1, 2}, {}});
  const std::filesystem::path dir = testing::FreshDir();
  CollectingSink sink;
  std::optional<ImportedTrial> t = ImportTrial(Write(dir, "plates.c3d", WriteC3d(spec)), ImportOptions{}, sink);
  ASSERT_TRUE(t) << testing::AllText(sink);
  const std::string text = testing::AllText(sink);
  EXPECT_NE(text.find("warning: force plate 1 is of TYPE 7; zmpkit reads TYPE 1 to 4: left out"), std::string::npos) << text;
  EXPECT_NE(text.find("warning: force plate 2: CHANNEL 3 is analog channel 9, but the file has 2 analog channels"),
            std::string::npos) << text;
  EXPECT_EQ(t->trial.Find(Role::kFootForce, "plate1"), nullptr);
  EXPECT_EQ(t->trial.Find(Role::kFootForce, "plate2"), nullptr);
  EXPECT_NE(t->trial.Find(Role::kOther, "marker:LHEE"), nullptr);
}

// Corrupt files: each is refused with an error naming the byte and what was expected.
struct Corruption {
  const char* name;
  void (*apply)(std::vector<std::uint8_t>&);
  const char* expected;  // a piece of the message
};

void ExpectRefused(const std::vector<std::uint8_t>& bytes, const std::string& expected, const std::string& name) {
  const std::filesystem::path dir = testing::FreshDir();
  CollectingSink sink;
  ImportOptions options;
  options.format = "c3d";
  std::optional<ImportedTrial> t = ImportTrial(Write(dir, name + ".c3d", bytes), options, sink);
  EXPECT_FALSE(t) << name;
  const std::string text = testing::AllText(sink);
  EXPECT_GE(sink.error_count(), 1u) << name;
  EXPECT_NE(text.find("byte "), std::string::npos) << name << ": " << text;
  EXPECT_NE(text.find(expected), std::string::npos) << name << ": " << text;
}

TEST(C3dReader, CorruptAndTruncatedFilesAreRefusedWithTheByteAndWhatWasExpected) {
  const std::vector<std::uint8_t> good = WriteC3d(SmallFile(C3dProcessor::kIntel, false));
  const std::size_t param = 512;  // the parameter section starts at block 2
  const Corruption cases[] = {
      {"short", [](std::vector<std::uint8_t>& b) { b.resize(100); }, "512-byte header"},
      {"key", [](std::vector<std::uint8_t>& b) { b[1] = 0x51; }, "0x50"},
      {"processor", [](std::vector<std::uint8_t>& b) { b[512 + 3] = 99; }, "processor type 99"},
      {"parameters_beyond_end", [](std::vector<std::uint8_t>& b) { b[0] = 200; }, "file ends"},
      {"data_truncated", [](std::vector<std::uint8_t>& b) { b.resize(b.size() - 512); }, "should hold 3 frames"},
      {"frames_absurd", [](std::vector<std::uint8_t>& b) { b[8] = 0xff, b[9] = 0xff; }, "should hold 65535 frames"},
      {"last_before_first", [](std::vector<std::uint8_t>& b) { b[6] = 9; }, "before its first frame"},
      {"rate_zero", [](std::vector<std::uint8_t>& b) {
         // POINT:RATE's value: find "RATE" in the POINT group's record and zero its float.
         for (std::size_t i = 512; i + 4 < b.size(); ++i) {
           if (b[i] == 'R' && b[i + 1] == 'A' && b[i + 2] == 'T' && b[i + 3] == 'E') {
             for (std::size_t k = 0; k < 4; ++k) b[i + 4 + 2 + 2 + k] = 0;
             break;
           }
         }
       }, "point frame rate 0"},
  };
  (void)param;
  for (const Corruption& c : cases) {
    std::vector<std::uint8_t> bytes = good;
    c.apply(bytes);
    ExpectRefused(bytes, c.expected, c.name);
  }
}

TEST(C3dReader, AbsurdParameterDimensionsAndLinksAreRefusedBeforeAnyAllocation) {
  // A float parameter claiming 255^7 values in a record of a few bytes.
  C3dTestFile spec = SmallFile(C3dProcessor::kIntel, false);
  spec.params.push_back({"POINT", "HUGE", 4, {255, 255, 255, 255, 255, 255, 255}, {1.0}, {}});
  ExpectRefused(WriteC3d(spec), "more than its record holds", "huge");
  // A record whose link to the next is 1: it would point into itself.
  std::vector<std::uint8_t> bytes = WriteC3d(SmallFile(C3dProcessor::kIntel, false));
  const std::size_t first = 512 + 4;
  const std::size_t link = first + 2 + bytes[first];
  bytes[link] = 1, bytes[link + 1] = 0;
  ExpectRefused(bytes, "offset to the next record is 1", "link");
  // FORCE_PLATFORM:USED 2 with one plate's parameters.
  spec = SmallFile(C3dProcessor::kIntel, false);
  spec.params.push_back({"FORCE_PLATFORM", "USED", 2, {}, {2}, {}});
  spec.params.push_back({"FORCE_PLATFORM", "TYPE", 2, {1}, {2}, {}});
  ExpectRefused(WriteC3d(spec), "FORCE_PLATFORM:USED is 2", "plates");
}

TEST(C3dReader, EveryTruncationOfAValidFileIsRefusedOrReadWithoutACrash) {
  const std::vector<std::uint8_t> good = WriteC3d(SmallFile(C3dProcessor::kSgi, true));
  std::size_t refused = 0;
  for (std::size_t n = 0; n < good.size(); n += 7) {
    const std::vector<std::uint8_t> cut(good.begin(), good.begin() + static_cast<std::ptrdiff_t>(n));
    try {
      io::c3d::DecodeC3d(cut);
    } catch (const io::c3d::ParseError& e) {
      ++refused;
      EXPECT_LE(e.offset(), good.size());
    }
  }
  // The data of 3 small frames is under one block: only the padding after it can go unread.
  EXPECT_GE(refused, good.size() / 7 - 512 / 7);
}

}  // namespace
}  // namespace zmpkit
