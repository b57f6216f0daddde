#include "support/trial_variants.h"

#include <fstream>
#include <sstream>

#include "support/test_paths.h"

namespace zmpkit::testing {
namespace fs = std::filesystem;

std::string ReadWholeFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> SplitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

fs::path WalkTrial() { return Samples("trials/walk4-stabilized"); }

std::string DeriveWalkTrial(const std::string& dir, const fs::path& csv, const std::vector<std::string>& drop_roles) {
  std::ostringstream out;
  bool dropping = false;
  for (const std::string& line : SplitLines(ReadWholeFile(WalkTrial() / "trial.yaml"))) {
    if (line.rfind("robot: ", 0) == 0) {
      out << "robot: " << fs::canonical(WalkTrial() / line.substr(7)).string() << "\n";
      continue;
    }
    if (line == "  - path: trial.csv") {
      out << "  - path: " << csv.string() << "\n";
      continue;
    }
    // A channel entry starts at "      - role:" and runs over the more deeply indented lines.
    if (line.rfind("      - ", 0) == 0) {
      dropping = false;
      for (const std::string& role : drop_roles) dropping = dropping || line == "      - role: " + role;
    } else if (line.rfind("        ", 0) != 0) {
      dropping = false;
    }
    if (!dropping) out << line << "\n";
  }
  const std::string manifest = dir + "/trial.yaml";
  std::ofstream(manifest) << out.str();
  return manifest;
}

fs::path CutWalkCsv(const std::string& dir, std::size_t samples) {
  const std::vector<std::string> lines = SplitLines(ReadWholeFile(WalkTrial() / "trial.csv"));
  const fs::path csv = fs::path(dir) / "cut.csv";
  std::ofstream out(csv);
  for (std::size_t i = 0; i <= samples && i < lines.size(); ++i) out << lines[i] << "\n";
  return csv;
}

}  // namespace zmpkit::testing
