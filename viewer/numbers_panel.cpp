// The numbers at the cursor (numbers_panel.h).
#include "zmpkit/viewer/numbers_panel.h"

#include <cmath>

#include <fmt/format.h>

namespace zmpkit::viewer {
namespace {

// Lengths are shown in millimetres (a ZMP error of centimetres reads better so); inside they are metres.
std::string Mm(double metres) { return std::isfinite(metres) ? fmt::format("{:8.1f}", metres * 1000.0) : "  masked"; }

// Series names are cut to the panel's name column, the cut marked.
std::string Name(const std::string& name, std::size_t width) {
  return name.size() > width ? name.substr(0, width - 1) + "~" : name;
}

std::string Newtons(double value) { return std::isfinite(value) ? fmt::format("{:7.1f} N", value) : " masked"; }

double At(const SeriesRows& p, Eigen::Index row, std::size_t k) {
  return row < p.rows() && static_cast<Eigen::Index>(k) < p.cols() ? p(row, static_cast<Eigen::Index>(k))
                                                                    : std::nan("");
}

}  // namespace

std::vector<PanelLine> NumbersAt(const ZmpAnalysis& a, const Navigation& navigation, std::size_t k) {
  using Kind = PanelLine::Kind;
  std::vector<PanelLine> lines;
  const auto add = [&lines](Kind kind, std::string text) { lines.push_back({kind, std::move(text)}); };
  add(Kind::kHeading, fmt::format("t = {:.4f} s   sample {} / {}", a.t[k], k, a.t.size() - 1));
  add(Kind::kValue, fmt::format("phase      {}", k < a.phase.size() ? std::string(ToString(a.phase[k])) : "unknown"));
  for (const FootAnalysis& foot : a.feet) {
    const double fz = k < foot.fz.size() ? foot.fz[k] : std::nan("");
    const bool contact = k < foot.contact.in_contact.size() && foot.contact.in_contact[k] != 0;
    add(std::isfinite(fz) ? Kind::kValue : Kind::kWarning,
        fmt::format("f_z {:<5} {}  {}", foot.geometry.left ? "left" : "right", Newtons(fz),
                    contact ? "contact" : "swing"));
  }

  add(Kind::kHeading, "ZMP                         x [mm]  y [mm]");
  for (const NamedZmp& zmp : a.ZmpSeriesIndex()) {
    const double x = At(zmp.series->p, 0, k), y = At(zmp.series->p, 1, k);
    add(std::isfinite(x) && std::isfinite(y) ? Kind::kValue : Kind::kWarning,
        fmt::format("{:<26}{}{}", Name(zmp.name, 26), Mm(x), Mm(y)));
  }

  const ZmpSeries* reference = a.FindZmp("zmp_full");
  const ZmpSeries* actual = a.FindZmp("zmp_actual");
  if (reference && actual) {
    const double ex = At(reference->p, 0, k) - At(actual->p, 0, k);
    const double ey = At(reference->p, 1, k) - At(actual->p, 1, k);
    add(Kind::kHeading, "error zmp_full - zmp_actual [mm]");
    add(std::isfinite(ex) && std::isfinite(ey) ? Kind::kValue : Kind::kWarning,
        fmt::format("x {}  y {}  |e| {}", Mm(ex), Mm(ey), Mm(std::hypot(ex, ey))));
  }

  add(Kind::kHeading, "margin (inside +) [mm]");
  for (const auto& [name, margin] : a.margins) {
    const double m = k < margin.size() ? margin[k] : std::nan("");
    add(std::isfinite(m) && m < 0.0 ? Kind::kWarning : Kind::kValue,
        std::isfinite(m) ? fmt::format("{:<26}{}", Name(name, 26), Mm(m)) : fmt::format("{:<26}    none", Name(name, 26)));
  }

  const std::vector<const FlaggedInterval*> active = navigation.FlagsAt(k);
  add(Kind::kHeading, fmt::format("flags here: {}", active.size()));
  if (active.empty()) add(Kind::kValue, "none");
  for (const FlaggedInterval* flag : active) {
    // The span first: a long series name may be cut at the panel's edge.
    add(Kind::kWarning, fmt::format("{:.2f}-{:.2f} s {}", a.t[flag->samples.begin],
                                    flag->samples.end < a.t.size() ? a.t[flag->samples.end] : a.t.back() + a.dt,
                                    flag->what));
  }
  return lines;
}

}  // namespace zmpkit::viewer
