#pragma once
// A minimal C3D writer for the C3D tests: small files of a known content in any processor format
// (Intel, DEC, SGI), int or float data, to check the reader's byte orders and VAX floats against
// each other and to make corrupt inputs. It writes what the c3d.org manual describes (512-byte
// header, parameter blocks, data blocks); it shares no code with lib/io/c3d (Debian packages no
// independent C3D writer: no ezc3d, BTK or python c3d).

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace zmpkit::testing {

enum class C3dProcessor : std::uint8_t { kIntel = 84, kDec = 85, kSgi = 86 };

struct C3dTestParam {
  std::string group, name;
  int type{4};                       // -1 char, 1 byte, 2 int16, 4 float
  std::vector<int> dims;
  std::vector<double> numbers;
  std::vector<std::string> strings;  // char: each padded to dims[0]
};

struct C3dTestFile {
  C3dProcessor processor{C3dProcessor::kIntel};
  bool real{false};
  double scale{0.1};                 // |POINT:SCALE|; negative is written for real
  double rate{100.0};
  std::size_t points{0}, channels{0}, samples_per_frame{1}, frames{0};
  std::vector<double> xyz;           // frames x points x 3, in point units
  std::vector<double> residual;      // frames x points (negative: invalid); empty: all 0
  std::vector<double> analog;        // frames x samples x channels, raw (before OFFSET/SCALE)
  std::vector<C3dTestParam> params;  // beyond POINT/ANALOG's USED, SCALE, RATE (written here)
};

class C3dBytes {
 public:
  explicit C3dBytes(C3dProcessor p) : p_(p) {}
  std::vector<std::uint8_t> b;
  void U8(int v) { b.push_back(static_cast<std::uint8_t>(v)); }
  void I16(int v) {
    const auto u = static_cast<std::uint16_t>(v);
    if (p_ == C3dProcessor::kSgi) U8(u >> 8), U8(u & 0xff);
    else U8(u & 0xff), U8(u >> 8);
  }
  void F32(double v) {
    const float f = static_cast<float>(v);
    if (p_ == C3dProcessor::kDec) {
      // VAX F: 4x the IEEE value's bits, 16-bit words swapped (zero stays zero).
      const std::uint32_t bits = f == 0.0f ? 0u : std::bit_cast<std::uint32_t>(f * 4.0f);
      U8((bits >> 16) & 0xff), U8(bits >> 24), U8(bits & 0xff), U8((bits >> 8) & 0xff);
      return;
    }
    const std::uint32_t bits = std::bit_cast<std::uint32_t>(f);
    if (p_ == C3dProcessor::kSgi) U8(bits >> 24), U8((bits >> 16) & 0xff), U8((bits >> 8) & 0xff), U8(bits & 0xff);
    else U8(bits & 0xff), U8((bits >> 8) & 0xff), U8((bits >> 16) & 0xff), U8(bits >> 24);
  }
  void Pad() { b.resize((b.size() + 511) / 512 * 512, 0); }

 private:
  C3dProcessor p_;
};

inline std::vector<std::uint8_t> WriteC3d(const C3dTestFile& f) {
  std::vector<C3dTestParam> params = {
      {"POINT", "USED", 2, {}, {static_cast<double>(f.points)}, {}},
      {"POINT", "SCALE", 4, {}, {f.real ? -f.scale : f.scale}, {}},
      {"POINT", "RATE", 4, {}, {f.rate}, {}},
      {"POINT", "UNITS", -1, {2}, {}, {"mm"}},
      {"ANALOG", "USED", 2, {}, {static_cast<double>(f.channels)}, {}},
      {"ANALOG", "RATE", 4, {}, {f.rate * static_cast<double>(f.samples_per_frame)}, {}},
  };
  params.insert(params.end(), f.params.begin(), f.params.end());
  std::vector<std::string> groups;
  for (const C3dTestParam& p : params) {
    bool seen = false;
    for (const std::string& g : groups) seen = seen || g == p.group;
    if (!seen) groups.push_back(p.group);
  }
  C3dBytes s(f.processor);
  s.U8(1), s.U8(0x50), s.U8(0), s.U8(static_cast<int>(f.processor));  // parameter section's first 4 bytes
  const auto record = [&](int id, const std::string& name, const std::vector<std::uint8_t>& body) {
    s.U8(static_cast<int>(name.size())), s.U8(id);
    for (char c : name) s.U8(c);
    s.I16(static_cast<int>(body.size()) + 2);
    s.b.insert(s.b.end(), body.begin(), body.end());
  };
  for (std::size_t g = 0; g < groups.size(); ++g) record(-static_cast<int>(g + 1), groups[g], {0});
  for (const C3dTestParam& p : params) {
    C3dBytes body(f.processor);
    body.U8(p.type), body.U8(static_cast<int>(p.dims.size()));
    for (int d : p.dims) body.U8(d);
    if (p.type == -1) {
      for (const std::string& str : p.strings) {
        for (int i = 0; i < p.dims[0]; ++i) body.U8(i < static_cast<int>(str.size()) ? str[static_cast<std::size_t>(i)] : ' ');
      }
    } else {
      for (double v : p.numbers) {
        if (p.type == 1) body.U8(static_cast<int>(v));
        else if (p.type == 2) body.I16(static_cast<int>(v));
        else body.F32(v);
      }
    }
    body.U8(0);  // no description
    std::size_t g = 0;
    while (groups[g] != p.group) ++g;
    record(static_cast<int>(g + 1), p.name, body.b);
  }
  s.U8(0), s.U8(0);  // end of the list
  s.Pad();
  const std::size_t parameter_blocks = s.b.size() / 512;
  s.b[2] = static_cast<std::uint8_t>(parameter_blocks);

  C3dBytes out(f.processor);
  out.U8(2), out.U8(0x50);
  out.I16(static_cast<int>(f.points));
  out.I16(static_cast<int>(f.channels * f.samples_per_frame));
  out.I16(1), out.I16(static_cast<int>(f.frames));
  out.I16(0);
  out.F32(f.real ? -f.scale : f.scale);
  out.I16(static_cast<int>(2 + parameter_blocks));
  out.I16(static_cast<int>(f.samples_per_frame));
  out.F32(f.rate);
  out.Pad();
  out.b.insert(out.b.end(), s.b.begin(), s.b.end());
  for (std::size_t k = 0; k < f.frames; ++k) {
    for (std::size_t p = 0; p < f.points; ++p) {
      const double r = f.residual.empty() ? 0.0 : f.residual[k * f.points + p];
      for (std::size_t c = 0; c < 3; ++c) {
        const double v = f.xyz[(k * f.points + p) * 3 + c];
        if (f.real) out.F32(v);
        else out.I16(static_cast<int>(std::lround(v / f.scale)));
      }
      if (f.real) out.F32(r);
      else out.I16(static_cast<int>(r));
    }
    for (std::size_t j = 0; j < f.samples_per_frame * f.channels; ++j) {
      const double v = f.analog[k * f.samples_per_frame * f.channels + j];
      if (f.real) out.F32(v);
      else out.I16(static_cast<int>(std::lround(v)));
    }
  }
  out.Pad();
  return out.b;
}

}  // namespace zmpkit::testing
