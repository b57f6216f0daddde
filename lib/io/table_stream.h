#pragma once
// A Stream read from one text table: which columns make which channel, in which unit. The
// cells go straight into each channel's `components x rows` block (no copy of the table).

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "io/assemble.h"
#include "io/text_table.h"
#include "zmpkit/core/diagnostics.h"

namespace zmpkit::io {

struct ChannelColumns {
  ChannelKey key;
  std::string frame;
  std::vector<std::string> components;  ///< one name per column
  std::vector<std::size_t> columns;     ///< 0-based columns of the table
  double to_si{1.0};                    ///< unit factor applied once, after parsing
  Interpolation how{Interpolation::kLinear};
  std::string source;                   ///< empty: "<file>: columns a-b"
};

struct StreamSpec {
  std::string format;                     ///< the importer's name, for the report
  std::size_t time_column{kNoTimeColumn};
  double time_to_si{1.0};                 ///< ms -> s etc.
  double implicit_rate_hz{0.0};           ///< without a time column: t = row / rate
  bool integer_stamps{false};             ///< keep llround(t * 1e9) as the original stamps
  std::vector<ChannelColumns> channels;
  double gap_factor{1.5};
};

/// Reads the table into a Stream. nullopt when a row had the wrong column count (an error was
/// reported) or no row survived.
std::optional<Stream> ReadStream(const std::filesystem::path& path, const TableShape& shape,
                                 const StreamSpec& spec, DiagnosticSink& sink);

/// "columns 2-4" (1-based, as a spreadsheet counts) for channel sources.
std::string ColumnRange(const std::vector<std::size_t>& columns);

}  // namespace zmpkit::io
