#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "zmpkit/render/figures.h"

namespace zmpkit::render {
namespace {

std::string HeaderCell(const std::string& name) {
  if (name.find_first_of(",\"\n\r") == std::string::npos) return name;
  std::string quoted = "\"";
  for (char c : name) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + "\"";
}

// 9 significant digits: a double's positions to well under a micrometre, as analysis_output.cpp.
std::string Cell(double value) { return std::isfinite(value) ? fmt::format("{:.9g}", value) : "nan"; }

}  // namespace

std::string FigureCsv(const FigureWithData& figure) {
  const std::size_t columns = std::max(figure.csv_header.size(), figure.csv_columns.size());
  std::size_t rows = 0;
  for (const auto& column : figure.csv_columns) rows = std::max(rows, column.size());
  std::string out;
  for (std::size_t c = 0; c < columns; ++c) {
    if (c > 0) out += ',';
    if (c < figure.csv_header.size()) out += HeaderCell(figure.csv_header[c]);
  }
  out += '\n';
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t c = 0; c < columns; ++c) {
      if (c > 0) out += ',';
      const bool present = c < figure.csv_columns.size() && r < figure.csv_columns[c].size();
      out += Cell(present ? figure.csv_columns[c][r] : std::nan(""));
    }
    out += '\n';
  }
  return out;
}

}  // namespace zmpkit::render
