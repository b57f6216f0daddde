#include "viewer/masked_walk.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "support/trial_variants.h"

namespace zmpkit::testing {
namespace {

std::vector<std::string> SplitCells(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
  return cells;
}

}  // namespace

std::string MaskedWalkTrial(const std::string& dir) {
  const std::vector<std::string> lines = SplitLines(ReadWholeFile(WalkTrial() / "trial.csv"));
  const std::vector<std::string> header = SplitCells(lines.at(0));
  std::vector<std::size_t> force, knee;
  for (std::size_t c = 0; c < header.size(); ++c) {
    if (header[c].rfind("foot_force:lfsensor.", 0) == 0) force.push_back(c);
    if (header[c] == "joint_positions.LLEG_KNEE_P") knee.push_back(c);
  }
  const std::filesystem::path csv = std::filesystem::path(dir) / "masked.csv";
  std::ofstream out(csv);
  out << lines[0] << "\n";
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const std::size_t sample = i - 1;
    std::vector<std::string> cells = SplitCells(lines[i]);
    if (sample >= kMaskedForceBegin && sample < kMaskedForceEnd) {
      for (std::size_t c : force) cells.at(c).clear();  // an empty cell is a missing value
    }
    if (sample >= kMaskedMotionBegin && sample < kMaskedMotionEnd) {
      for (std::size_t c : knee) cells.at(c).clear();
    }
    for (std::size_t c = 0; c < cells.size(); ++c) out << (c ? "," : "") << cells[c];
    out << "\n";
  }
  out.close();
  return DeriveWalkTrial(dir, std::filesystem::absolute(csv), {});
}

}  // namespace zmpkit::testing
