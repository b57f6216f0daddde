// The data section: per frame, each point's x, y, z and residual word, then the frame's analog
// samples (sample by sample, channel by channel), as 16-bit integers or floats. Its whole extent
// is checked against the file before one value is read.

#include <cmath>

#include <fmt/format.h>

#include "io/c3d/c3d_file.h"

namespace zmpkit::io::c3d {

namespace {

// A parameter's numbers or strings; empty when the file does not have it.
std::vector<double> Numbers(const C3dFile& file, std::string_view group, std::string_view name) {
  const Parameter* p = file.Find(group, name);
  return p ? p->numbers : std::vector<double>{};
}

std::vector<std::string> Strings(const C3dFile& file, std::string_view group, std::string_view name) {
  const Parameter* p = file.Find(group, name);
  return p ? p->strings : std::vector<std::string>{};
}

// Labels for `n` items: LABELS, then LABEL2, LABEL3, ... (the manual's overflow groups of 255),
// then generated names, with a note when any are generated.
std::vector<std::string> Labels(C3dFile& file, std::string_view group, std::size_t n, const char* stem) {
  std::vector<std::string> labels = Strings(file, group, "LABELS");
  for (int k = 2; labels.size() < n && k < 100; ++k) {
    const std::vector<std::string> more = Strings(file, group, fmt::format("LABELS{}", k));
    if (more.empty()) break;
    labels.insert(labels.end(), more.begin(), more.end());
  }
  std::size_t generated = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (i >= labels.size()) labels.push_back("");
    if (labels[i].empty()) labels[i] = fmt::format("{}{}", stem, i + 1), ++generated;
  }
  labels.resize(n);
  if (generated) {
    file.notes.push_back(fmt::format("{}:LABELS names {} of {} {}s; the others are named {}<n>", group, n - generated, n,
                                     stem == std::string_view("analog") ? "channel" : stem, stem));
  }
  return labels;
}

// The data section's layout and scaling, for the frame loop.
struct Samples {
  const std::uint8_t* data;  // the first frame; its whole extent checked by the caller
  std::size_t frame_bytes, points, channels;
  double abs_scale;
  bool unsigned_analog;
  const std::vector<double>& offset;
  const std::vector<double>& scale;
  double gen_scale;
};

// One instance per processor and storage, so each value's decoding inlines into the loop.
template <Processor P, bool Real>
void DecodeFrames(const Samples& in, C3dFile& file) {
  constexpr std::size_t width = Real ? 4 : 2;
  double* points = file.points.data();
  double* analog = file.analog.data();
  for (std::size_t f = 0; f < file.frames; ++f) {
    const std::uint8_t* at = in.data + f * in.frame_bytes;
    for (std::size_t p = 0; p < in.points; ++p, at += 4 * width) {
      double xyz[3];
      double residual = 0;
      if constexpr (Real) {
        for (std::size_t c = 0; c < 3; ++c) xyz[c] = LoadF32<P>(at + 4 * c);
        residual = LoadF32<P>(at + 12);
      } else {
        for (std::size_t c = 0; c < 3; ++c) xyz[c] = static_cast<std::int16_t>(LoadU16<P>(at + 2 * c)) * in.abs_scale;
        residual = static_cast<std::int16_t>(LoadU16<P>(at + 6));
      }
      // A negative residual word marks the sample invalid (its coordinates are meaningless).
      if (!(residual >= 0) || !std::isfinite(xyz[0]) || !std::isfinite(xyz[1]) || !std::isfinite(xyz[2])) {
        ++file.invalid_point_samples;
        continue;
      }
      double* out = points + (f * in.points + p) * 3;  // column f, rows 3p..3p+2 (column-major)
      out[0] = xyz[0], out[1] = xyz[1], out[2] = xyz[2];
    }
    for (std::size_t s = 0; s < file.analog_per_point; ++s) {
      double* out = analog + (f * file.analog_per_point + s) * in.channels;
      for (std::size_t c = 0; c < in.channels; ++c, at += width) {
        double raw = 0;
        if constexpr (Real) raw = LoadF32<P>(at);
        else raw = in.unsigned_analog ? LoadU16<P>(at) : static_cast<std::int16_t>(LoadU16<P>(at));
        out[c] = (raw - in.offset[c]) * in.scale[c] * in.gen_scale;
      }
    }
  }
}

}  // namespace

std::optional<double> LengthUnitToMetres(std::string unit) {
  for (char& c : unit) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (unit == "mm") return 1e-3;
  if (unit == "cm") return 1e-2;
  if (unit == "m") return 1.0;
  return std::nullopt;
}

void ReadData(const Bytes& bytes, C3dFile& file) {
  const Header& h = file.header;
  const std::size_t points = h.points;
  std::size_t channels = 0;
  file.analog_per_point = 0;
  if (h.analog_per_frame > 0) {
    file.analog_per_point = h.analog_samples_per_frame;
    if (file.analog_per_point == 0 || h.analog_per_frame % file.analog_per_point != 0) {
      throw ParseError(18, fmt::format("the header has {} analog values per frame and {} samples per frame (word 10); "
                                       "expected a whole number of channels",
                                       h.analog_per_frame, h.analog_samples_per_frame));
    }
    channels = h.analog_per_frame / file.analog_per_point;
  }
  if (h.last_frame < h.first_frame) {
    throw ParseError(6, fmt::format("the header's last frame {} is before its first frame {}", h.last_frame, h.first_frame));
  }
  file.first_frame = h.first_frame;
  file.frames = h.last_frame - h.first_frame + 1;
  // Files longer than 65535 frames carry the true range in TRIAL:ACTUAL_START_FIELD/END_FIELD
  // (two 16-bit words each, low word first).
  const std::vector<double> start = Numbers(file, "TRIAL", "ACTUAL_START_FIELD");
  const std::vector<double> stop = Numbers(file, "TRIAL", "ACTUAL_END_FIELD");
  // Integer parameters hold int16 values: a word above 32767 reads back negative.
  const auto word = [](double v) { return v >= -32768 && v <= 65535 ? static_cast<std::size_t>(v < 0 ? v + 65536 : v) : 0u; };
  if (start.size() >= 2 && stop.size() >= 2) {
    const auto field = [&](const std::vector<double>& w) { return word(w[0]) + 65536u * word(w[1]); };
    const std::size_t a = field(start), b = field(stop);
    if (b >= a && (b != h.last_frame || a != h.first_frame)) {
      file.first_frame = a;
      file.frames = b - a + 1;
      file.notes.push_back(fmt::format("frames {}..{} from TRIAL:ACTUAL_START_FIELD/END_FIELD (the header says {}..{})",
                                       a, b, h.first_frame, h.last_frame));
    }
  }
  const std::vector<double> scale_param = Numbers(file, "POINT", "SCALE");
  const double scale = scale_param.empty() ? h.scale : scale_param[0];
  file.real = scale < 0;
  if (!std::isfinite(scale)) throw ParseError(12, "the point scale factor is not a finite number");
  const std::vector<double> rate_param = Numbers(file, "POINT", "RATE");
  file.point_rate_hz = rate_param.empty() ? h.rate_hz : rate_param[0];
  if (!(file.point_rate_hz > 0.0 && file.point_rate_hz <= 1e6)) {
    throw ParseError(20, fmt::format("point frame rate {} Hz (POINT:RATE or header words 11-12); expected a rate in "
                                     "(0, 1e6] Hz",
                                     file.point_rate_hz));
  }
  std::size_t data_block = h.data_block;
  if (data_block == 0) {
    const std::vector<double> d = Numbers(file, "POINT", "DATA_START");
    if (!d.empty() && d[0] >= 1 && d[0] <= 65535) data_block = static_cast<std::size_t>(d[0]);
  }
  if (data_block == 0) throw ParseError(16, "the header's data block (word 9) is 0 and POINT:DATA_START is absent");
  const std::size_t width = file.real ? 4 : 2;
  const std::size_t frame_bytes = (4 * points + channels * file.analog_per_point) * width;
  const std::size_t offset = (data_block - 1) * 512;
  const std::size_t available = offset <= bytes.size() ? bytes.size() - offset : 0;
  if (frame_bytes > 0 && file.frames > available / frame_bytes) {
    throw ParseError(std::min(offset, bytes.size()),
                     fmt::format("the data section from byte {} should hold {} frames of {} bytes ({} points, {} analog "
                                 "values per frame, {}), {} bytes, but the file has {} bytes there",
                                 offset, file.frames, frame_bytes, points, channels * file.analog_per_point,
                                 file.real ? "float" : "int16", file.frames * frame_bytes, available));
  }
  file.point_labels = Labels(file, "POINT", points, "point");
  const std::vector<std::string> units = Strings(file, "POINT", "UNITS");
  file.point_units = units.empty() ? "" : units[0];
  file.analog_labels = Labels(file, "ANALOG", channels, "analog");
  file.analog_units = Strings(file, "ANALOG", "UNITS");
  file.analog_units.resize(channels);

  // Analog scaling: (raw - OFFSET[c]) x SCALE[c] x GEN_SCALE.
  std::vector<double> a_scale = Numbers(file, "ANALOG", "SCALE");
  std::vector<double> a_offset = Numbers(file, "ANALOG", "OFFSET");
  const std::vector<double> gen = Numbers(file, "ANALOG", "GEN_SCALE");
  const double gen_scale = gen.empty() ? 1.0 : gen[0];
  if (channels > 0) {
    if (gen.empty()) file.warnings.push_back("ANALOG:GEN_SCALE is absent; taken as 1");
    if (a_scale.size() < channels) {
      file.warnings.push_back(fmt::format("ANALOG:SCALE has {} values for {} channels; the rest taken as 1", a_scale.size(), channels));
    }
    if (a_offset.size() < channels) {
      file.warnings.push_back(fmt::format("ANALOG:OFFSET has {} values for {} channels; the rest taken as 0", a_offset.size(), channels));
    }
  }
  a_scale.resize(channels, 1.0);
  a_offset.resize(channels, 0.0);
  const std::vector<std::string> format = Strings(file, "ANALOG", "FORMAT");
  const bool unsigned_analog = !format.empty() && format[0].starts_with("UNSIGNED");
  if (!file.real && unsigned_analog) {
    // OFFSET is an int16 parameter; an unsigned offset above 32767 reads back negative.
    for (double& o : a_offset) o = o < 0 ? o + 65536.0 : o;
  }

  file.points.setConstant(static_cast<Eigen::Index>(3 * points), static_cast<Eigen::Index>(file.frames),
                          std::numeric_limits<double>::quiet_NaN());
  file.analog.resize(static_cast<Eigen::Index>(channels), static_cast<Eigen::Index>(file.frames * file.analog_per_point));
  const Samples layout{bytes.data() + offset, frame_bytes, points, channels, std::abs(scale), unsigned_analog, a_offset,
                       a_scale, gen_scale};
  switch (file.processor) {
    case Processor::kIntel: file.real ? DecodeFrames<Processor::kIntel, true>(layout, file) : DecodeFrames<Processor::kIntel, false>(layout, file); break;
    case Processor::kDec: file.real ? DecodeFrames<Processor::kDec, true>(layout, file) : DecodeFrames<Processor::kDec, false>(layout, file); break;
    case Processor::kSgi: file.real ? DecodeFrames<Processor::kSgi, true>(layout, file) : DecodeFrames<Processor::kSgi, false>(layout, file); break;
  }
}

C3dFile DecodeC3d(std::span<const std::uint8_t> data) {
  Bytes bytes(data);
  if (data.size() < 512) {
    throw ParseError(0, fmt::format("a C3D file starts with a 512-byte header block; this file has {} bytes", data.size()));
  }
  if (data[1] != 0x50) {
    throw ParseError(1, fmt::format("byte 2 of a C3D header is 0x50 (80); this file has {}", data[1]));
  }
  C3dFile file;
  const std::size_t parameter_block = data[0];
  if (parameter_block == 0) throw ParseError(0, "the header's parameter block number (byte 1) is 0; expected 1 or more");
  file.processor = DetectProcessor(bytes, parameter_block);
  bytes.set_processor(file.processor);
  file.header = ReadHeader(bytes);
  ReadParameters(bytes, file);
  ReadData(bytes, file);
  return file;
}

}  // namespace zmpkit::io::c3d
