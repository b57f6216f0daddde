#include "io/table_stream.h"

#include <sys/mman.h>

#include <cstdint>

#include <fmt/format.h>

namespace zmpkit::io {

namespace {
// A long log's blocks are hundreds of MB: backing them with 2 MB pages cuts the page faults
// (a large share of the import time) by 512x. Only a hint; a kernel without THP ignores it.
// (Prefaulting the whole reservation with MADV_POPULATE_WRITE saved at most 5 % more but would
// make an overestimated row count cost real memory: not done.)
void PrepareBlock(void* data, std::size_t bytes) {
  if (bytes == 0) return;
  constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
  const auto begin = (reinterpret_cast<std::uintptr_t>(data) + kHuge - 1) & ~(kHuge - 1);
  const auto end = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~(kHuge - 1);
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
}

}  // namespace

std::string ColumnRange(const std::vector<std::size_t>& columns) {
  if (columns.empty()) return "no columns";
  bool consecutive = true;
  for (std::size_t i = 1; i < columns.size(); ++i) consecutive = consecutive && columns[i] == columns[i - 1] + 1;
  if (columns.size() == 1) return fmt::format("column {}", columns[0] + 1);
  if (consecutive) return fmt::format("columns {}-{}", columns.front() + 1, columns.back() + 1);
  std::string out = "columns ";
  for (std::size_t i = 0; i < columns.size(); ++i) out += fmt::format("{}{}", i ? "," : "", columns[i] + 1);
  return out;
}

namespace {

// The stream's time vector and one `components x rows` block per channel, grown on demand.
// Growing a column-major block by columns is a realloc (mremap for blocks this large): no copy.
class StreamStore final : public RowStore {
 public:
  StreamStore(const TableShape& shape, const StreamSpec& spec, std::vector<double>& t,
              std::vector<Eigen::MatrixXd>& blocks)
      : spec_(spec), t_(t), blocks_(blocks), targets_(shape.columns) {
    blocks_.reserve(spec.channels.size());
    for (const ChannelColumns& channel : spec.channels) {
      blocks_.emplace_back(static_cast<Eigen::Index>(channel.columns.size()), 0);
    }
  }

  std::span<const ColumnTarget> Reserve(std::size_t rows) override {
    if (spec_.time_column != kNoTimeColumn) {
      t_.resize(rows);
      PrepareBlock(t_.data(), rows * sizeof(double));
      targets_[spec_.time_column] = {t_.data(), 1};
    }
    for (std::size_t j = 0; j < spec_.channels.size(); ++j) {
      const ChannelColumns& channel = spec_.channels[j];
      Eigen::MatrixXd& block = blocks_[j];
      block.conservativeResize(Eigen::NoChange, static_cast<Eigen::Index>(rows));
      PrepareBlock(block.data(), static_cast<std::size_t>(block.size()) * sizeof(double));
      for (std::size_t k = 0; k < channel.columns.size(); ++k) {
        targets_[channel.columns[k]] = {block.data() + k, channel.columns.size()};
      }
    }
    return targets_;
  }

 private:
  const StreamSpec& spec_;
  std::vector<double>& t_;
  std::vector<Eigen::MatrixXd>& blocks_;
  std::vector<ColumnTarget> targets_;
};

}  // namespace

std::optional<Stream> ReadStream(const std::filesystem::path& path, const TableShape& shape,
                                 const StreamSpec& spec, DiagnosticSink& sink) {
  Stream stream;
  // An importer maps columns by the format's layout (a .hip is time + roll pitch yaw): a file
  // with fewer columns than that is an error here, never a write past the row.
  bool columns_ok = true;
  const auto check = [&](std::size_t column, const std::string& what) {
    if (column < shape.columns) return;
    sink.Error(path.string(), shape.header_line, 0,
               fmt::format("{} expected in column {}, but the rows have {} column{}", what, column + 1, shape.columns,
                           shape.columns == 1 ? "" : "s"));
    columns_ok = false;
  };
  if (spec.time_column != kNoTimeColumn) check(spec.time_column, "time");
  for (const ChannelColumns& channel : spec.channels) {
    for (std::size_t k = 0; k < channel.columns.size() && columns_ok; ++k) {
      check(channel.columns[k], fmt::format("{}.{}", ChannelLabel(channel.key),
                                            k < channel.components.size() ? channel.components[k] : std::to_string(k)));
    }
  }
  if (!columns_ok) return std::nullopt;
  std::vector<Eigen::MatrixXd> blocks;
  std::vector<std::string> labels(shape.columns);
  for (std::size_t c = 0; c < shape.columns; ++c) {
    labels[c] = c < shape.names.size() ? fmt::format("column {} '{}'", c + 1, shape.names[c]) : fmt::format("column {}", c + 1);
  }
  if (spec.time_column != kNoTimeColumn) labels[spec.time_column] = "time";
  for (const ChannelColumns& channel : spec.channels) {
    for (std::size_t k = 0; k < channel.columns.size(); ++k) {
      labels[channel.columns[k]] = fmt::format("{}.{}", ChannelLabel(channel.key), channel.components[k]);
    }
  }
  StreamStore store(shape, spec, stream.t, blocks);
  stream.report.format = spec.format;
  const TableRead read = ReadTable(path, shape, spec.time_column, store, labels, stream.report, sink);
  if (read.errors > 0) return std::nullopt;
  if (read.rows == 0) {
    sink.Error(path.string(), 0, 0, "no row survived the checks above; nothing to import");
    return std::nullopt;
  }
  const std::size_t rows = read.rows;
  if (spec.time_column != kNoTimeColumn) {
    stream.t.resize(rows);
    stream.t.shrink_to_fit();
    if (spec.time_to_si != 1.0) {
      for (double& t : stream.t) t *= spec.time_to_si;
    }
  } else {
    stream.t.resize(rows);
    for (std::size_t i = 0; i < rows; ++i) stream.t[i] = static_cast<double>(i) / spec.implicit_rate_hz;
  }
  if (spec.integer_stamps) stream.stamp_ns = StampsNs(stream.t);
  for (std::size_t j = 0; j < spec.channels.size(); ++j) {
    const ChannelColumns& spec_channel = spec.channels[j];
    Eigen::MatrixXd& block = blocks[j];
    // Shrinking the columns of a column-major block is a realloc in place, not a copy.
    if (static_cast<std::size_t>(block.cols()) != rows) block.conservativeResize(Eigen::NoChange, static_cast<Eigen::Index>(rows));
    if (spec_channel.to_si != 1.0) block *= spec_channel.to_si;
    Channel channel;
    channel.key = spec_channel.key;
    channel.frame = spec_channel.frame;
    channel.source = spec_channel.source.empty()
                         ? fmt::format("{}: {}", path.filename().string(), ColumnRange(spec_channel.columns))
                         : spec_channel.source;
    channel.series = Series::FromValues(spec_channel.components, std::move(block));
    block = Eigen::MatrixXd();
    stream.report.channels.push_back(fmt::format("{} ({} component{}, {})", ChannelLabel(channel.key),
                                                 spec_channel.components.size(),
                                                 spec_channel.components.size() == 1 ? "" : "s",
                                                 ColumnRange(spec_channel.columns)));
    stream.Add(std::move(channel), spec_channel.how);
  }
  AnalyzeStamps(stream.t, read.lines, spec.gap_factor, stream.report, sink);
  return stream;
}

}  // namespace zmpkit::io
