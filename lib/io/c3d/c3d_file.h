#pragma once
// A C3D file decoded into plain data, before any mapping to a Trial: the header, every parameter
// (read generically, group by group) and the point and analog samples, scaled. The layout follows
// the c3d.org manual: 512-byte blocks of 16-bit words; block 1 the header, the parameter section
// at the block the header's first byte names, the data at the block header word 9 names.

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "io/c3d/bytes.h"

namespace zmpkit::io::c3d {

/// One parameter: `GROUP:NAME`, its type (-1 char, 1 byte, 2 int16, 4 float), dimensions (first
/// fastest) and values: numbers for numeric types, strings for char (dims[0] is their length,
/// trailing blanks trimmed).
struct Parameter {
  std::string group;
  std::string name;
  int type{0};
  std::vector<int> dims;
  std::vector<double> numbers;
  std::vector<std::string> strings;
  std::string description;
  std::size_t offset{0};  ///< byte of its record, for messages
};

struct Header {
  std::size_t parameter_block{0};   ///< 1-based
  std::size_t data_block{0};        ///< 1-based
  std::size_t points{0};
  std::size_t analog_per_frame{0};  ///< analog values per point frame: channels x samples per frame
  std::size_t first_frame{0};
  std::size_t last_frame{0};
  double scale{0.0};                ///< < 0: REAL (float) storage
  double rate_hz{0.0};
  std::size_t analog_samples_per_frame{0};
};

struct C3dFile {
  Processor processor{Processor::kIntel};
  Header header;
  std::vector<Parameter> parameters;
  std::vector<std::string> notes;     ///< repairs and oddities the user should see
  std::vector<std::string> warnings;

  bool real{false};                   ///< float storage (else 16-bit integers)
  double point_rate_hz{0.0};
  std::size_t analog_per_point{0};    ///< analog samples per channel per point frame
  std::size_t frames{0};
  std::size_t first_frame{1};
  std::vector<std::string> point_labels;   ///< one per point (generated when LABELS is short)
  std::string point_units;
  /// x, y, z of point i at rows 3i..3i+2, one column per frame, in POINT:UNITS; NaN where the
  /// residual word marks the sample invalid.
  Eigen::MatrixXd points;
  std::vector<std::string> analog_labels;
  std::vector<std::string> analog_units;
  /// channel c at row c, frames x analog_per_point columns: (raw - OFFSET) x SCALE x GEN_SCALE.
  Eigen::MatrixXd analog;
  std::size_t invalid_point_samples{0};

  /// The parameter `group:name` (case-insensitive), or nullptr.
  const Parameter* Find(std::string_view group, std::string_view name) const;
};

/// Decodes `bytes` (the whole file). Throws ParseError for a malformed file.
C3dFile DecodeC3d(std::span<const std::uint8_t> bytes);

/// Parts of DecodeC3d, each in its own file.
Header ReadHeader(const Bytes& bytes);
/// The processor type byte of the parameter section at `parameter_block` (1-based).
Processor DetectProcessor(const Bytes& bytes, std::size_t parameter_block);
/// Reads every parameter record; notes about odd records go to file.notes.
void ReadParameters(const Bytes& bytes, C3dFile& file);
void ReadData(const Bytes& bytes, C3dFile& file);

/// Factor from a length unit ("mm", "cm", "m") to metres; nullopt for an unknown one.
std::optional<double> LengthUnitToMetres(std::string unit);

}  // namespace zmpkit::io::c3d
