// ROS 2 bag reading (issue 19): a 1 kHz sensor_msgs/JointState stream of a 30-joint robot in zstd
// (level 3) MCAP chunks of 1 MiB, written once to a temporary file, then read by zmpkit's MCAP
// reader: the container alone (chunks decompressed, CRCs checked, messages delivered), and with
// every message decoded by its ros2msg definition (CDR, flattened to named values). Throughput is
// of the compressed file, the unit ("MB/s of zstd-compressed MCAP").

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include <benchmark/benchmark.h>
#include <unistd.h>

#include "io/bag/cdr_decoder.h"
#include "io/bag/crc32.h"
#include "io/bag/mcap_bag.h"
#include "io/bag/mcap_test_writer.h"
#include "io/bag/ros2msg.h"

namespace {

using zmpkit::testing::McapTestWriter;
using Buffer = std::vector<std::byte>;

constexpr int kJoints = 30;
constexpr const char* kJointState =
    "std_msgs/Header header\nstring[] name\nfloat64[] position\nfloat64[] velocity\nfloat64[] effort\n"
    "================================================================================\n"
    "MSG: std_msgs/Header\nbuiltin_interfaces/Time stamp\nstring frame_id\n"
    "================================================================================\n"
    "MSG: builtin_interfaces/Time\nint32 sec\nuint32 nanosec\n";

// A little-endian XCDR1 writer: values aligned to their size from after the 4-byte header.
class Cdr {
 public:
  Cdr() { bytes_ = {std::byte{0}, std::byte{1}, std::byte{0}, std::byte{0}}; }
  template <typename T>
  Cdr& Put(T value) {
    while ((bytes_.size() - 4) % sizeof(T) != 0) bytes_.push_back(std::byte{0});
    const auto* p = reinterpret_cast<const std::byte*>(&value);
    bytes_.insert(bytes_.end(), p, p + sizeof(T));
    return *this;
  }
  Cdr& Str(const std::string& s) {
    Put<std::uint32_t>(static_cast<std::uint32_t>(s.size() + 1));
    const auto* p = reinterpret_cast<const std::byte*>(s.c_str());
    bytes_.insert(bytes_.end(), p, p + s.size() + 1);
    return *this;
  }
  std::string str() const { return {reinterpret_cast<const char*>(bytes_.data()), bytes_.size()}; }

 private:
  Buffer bytes_;
};

std::string JointStateMessage(int k) {
  Cdr cdr;
  cdr.Put<std::int32_t>(k / 1000).Put<std::uint32_t>(static_cast<std::uint32_t>(k % 1000) * 1000000u).Str("base_link");
  cdr.Put<std::uint32_t>(kJoints);
  for (int j = 0; j < kJoints; ++j) cdr.Str("joint_" + std::to_string(j));
  for (int array = 0; array < 3; ++array) {
    cdr.Put<std::uint32_t>(kJoints);
    for (int j = 0; j < kJoints; ++j) cdr.Put<double>(0.5 * std::sin(0.001 * k * (j + 1) + array));
  }
  return cdr.str();
}

// The bag file: Header, then chunks of ~1 MiB of messages (each with its MessageIndex-less
// records), DataEnd, Footer. `messages` JointStates at 1 kHz.
std::filesystem::path WriteBag(int messages) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() / ("zmpkit_bag_bench_" + std::to_string(getpid()) + ".mcap");
  Buffer file = McapTestWriter::Magic();
  Buffer header;
  McapTestWriter::Str(header, "ros2"), McapTestWriter::Str(header, "zmpkit bench");
  McapTestWriter::Record(file, 0x01, header);
  Buffer records;
  McapTestWriter::Record(records, 0x03, McapTestWriter::Schema(1, "sensor_msgs/msg/JointState", "ros2msg", kJointState));
  McapTestWriter::Record(records, 0x04, McapTestWriter::Channel(1, 1, "/joint_states", "cdr"));
  const auto flush = [&] {
    const Buffer packed = McapTestWriter::Compress("zstd", records);
    Buffer chunk;
    McapTestWriter::Int<std::uint64_t>(chunk, 0), McapTestWriter::Int<std::uint64_t>(chunk, 0);
    McapTestWriter::Int<std::uint64_t>(chunk, records.size());
    McapTestWriter::Int<std::uint32_t>(chunk, zmpkit::bag::Crc32(records));
    McapTestWriter::Str(chunk, "zstd");
    McapTestWriter::Int<std::uint64_t>(chunk, packed.size());
    chunk.insert(chunk.end(), packed.begin(), packed.end());
    McapTestWriter::Record(file, 0x06, chunk);
    records.clear();
  };
  for (int k = 0; k < messages; ++k) {
    McapTestWriter::Record(records, 0x05, McapTestWriter::Message(1, static_cast<std::uint32_t>(k), 1000000ull * k, JointStateMessage(k)));
    if (records.size() >= (1u << 20)) flush();
  }
  if (!records.empty()) flush();
  Buffer data_end;
  McapTestWriter::Int<std::uint32_t>(data_end, zmpkit::bag::Crc32(file));
  McapTestWriter::Record(file, 0x0F, data_end);
  Buffer footer;
  McapTestWriter::Int<std::uint64_t>(footer, 0), McapTestWriter::Int<std::uint64_t>(footer, 0), McapTestWriter::Int<std::uint32_t>(footer, 0);
  McapTestWriter::Record(file, 0x02, footer);
  const Buffer magic = McapTestWriter::Magic();
  file.insert(file.end(), magic.begin(), magic.end());
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(file.data()), static_cast<std::streamsize>(file.size()));
  return path;
}

const std::filesystem::path& Bag() {
  static const std::filesystem::path path = WriteBag(120000);  // 2 minutes at 1 kHz
  return path;
}

class Sum final : public zmpkit::bag::cdr::Visitor {
 public:
  void Value(std::string_view, const zmpkit::bag::cdr::Scalar& value) override { sum += value.ToDouble(); }
  void Text(std::string_view, std::string_view text) override { sum += static_cast<double>(text.size()); }
  double sum{0.0};
};

void BM_McapContainer(benchmark::State& state) {
  const auto size = std::filesystem::file_size(Bag());
  std::uint64_t uncompressed = 0;
  for (auto _ : state) {
    zmpkit::CountingSink sink;
    auto bag = zmpkit::bag::OpenMcapBag(Bag(), {}, sink);
    std::uint64_t bytes = 0;
    bag->ReadMessages([&](const zmpkit::bag::BagMessage& m) { bytes += m.data.size(); return true; }, sink);
    if (sink.errors() != 0) state.SkipWithError("read failed");
    uncompressed = bytes;
    benchmark::DoNotOptimize(bytes);
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * size));
  state.counters["file_MB"] = static_cast<double>(size) / 1e6;
  state.counters["messages_MB"] = static_cast<double>(uncompressed) / 1e6;
}
BENCHMARK(BM_McapContainer)->Unit(benchmark::kMillisecond);

void BM_McapDecodeEveryMessage(benchmark::State& state) {
  const auto size = std::filesystem::file_size(Bag());
  zmpkit::CountingSink sink;
  const auto definition = zmpkit::bag::ros2::ParseRos2Msg("sensor_msgs/msg/JointState", kJointState, "bench", sink);
  for (auto _ : state) {
    auto bag = zmpkit::bag::OpenMcapBag(Bag(), {}, sink);
    Sum sum;
    bag->ReadMessages([&](const zmpkit::bag::BagMessage& m) { return zmpkit::bag::cdr::Decode(*definition, m.data, sum).ok(); }, sink);
    if (sink.errors() != 0) state.SkipWithError("decode failed");
    benchmark::DoNotOptimize(sum.sum);
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * size));
}
BENCHMARK(BM_McapDecodeEveryMessage)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  std::filesystem::remove(Bag());
  return 0;
}
