// Writes the C3D fuzz seeds (tests/fuzz/seeds/c3d/) with the tests' small writer: one file per
// processor and storage, and one with a TYPE 2 and a TYPE 4 force plate, Y-up screen axes and
// events, so that the fuzzer starts inside every part of the reader. Made by hand, not at build:
//   g++ -std=c++20 -I tests tests/fuzz/make_c3d_seeds.cpp -o /tmp/make_c3d_seeds && /tmp/make_c3d_seeds tests/fuzz/seeds/c3d

#include <fstream>
#include <string>

#include "io/c3d_writer.h"

using namespace zmpkit::testing;

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const std::string dir = argv[1];
  const auto write = [&](const std::string& name, const C3dTestFile& f) {
    const std::vector<std::uint8_t> b = WriteC3d(f);
    std::ofstream(dir + "/" + name, std::ios::binary).write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
  };
  for (auto [processor, tag] : {std::pair{C3dProcessor::kIntel, "intel"}, {C3dProcessor::kDec, "dec"}, {C3dProcessor::kSgi, "sgi"}}) {
    for (bool real : {false, true}) {
      C3dTestFile f;
      f.processor = processor;
      f.real = real;
      f.points = 1, f.frames = 2, f.channels = 6, f.samples_per_frame = 2;
      f.xyz = {10, 20, 30, 11, 21, 31};
      f.residual = {1, -1};
      for (int i = 0; i < 24; ++i) f.analog.push_back(2048 + 40 * (i % 6) - 100);
      f.params = {{"ANALOG", "SCALE", 4, {6}, {1, 1, -2, 100, 100, 100}, {}},
                  {"ANALOG", "OFFSET", 2, {6}, {2048, 2048, 2048, 2048, 2048, 2048}, {}},
                  {"ANALOG", "GEN_SCALE", 4, {}, {1}, {}},
                  {"ANALOG", "UNITS", -1, {3, 6}, {}, {"N", "N", "N", "Nmm", "Nmm", "Nmm"}},
                  {"FORCE_PLATFORM", "USED", 2, {}, {1}, {}},
                  {"FORCE_PLATFORM", "TYPE", 2, {1}, {real ? 4.0 : 2.0}, {}},
                  {"FORCE_PLATFORM", "CORNERS", 4, {3, 4, 1}, {400, 600, 0, 0, 600, 0, 0, 0, 0, 400, 0, 0}, {}},
                  {"FORCE_PLATFORM", "ORIGIN", 4, {3, 1}, {1, -2, 40}, {}},
                  {"FORCE_PLATFORM", "CHANNEL", 2, {6, 1}, {1, 2, 3, 4, 5, 6}, {}},
                  {"FORCE_PLATFORM", "CAL_MATRIX", 4, {6, 6, 1}, std::vector<double>(36, 0.5), {}},
                  {"POINT", "Y_SCREEN", -1, {2}, {}, {real ? "+Y" : "+Z"}},
                  {"EVENT", "USED", 2, {}, {1}, {}},
                  {"EVENT", "LABELS", -1, {11, 1}, {}, {"Foot Strike"}},
                  {"EVENT", "TIMES", 4, {2, 1}, {0, 0.01}, {}}};
      write(std::string(tag) + (real ? "_real" : "_int") + ".c3d", f);
    }
  }
  return 0;
}
