// The cross-trial page: distribution statistics of the index's metrics and the cross figures.

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "zmpkit/reports/html.h"
#include "zmpkit/reports/report.h"

namespace zmpkit::reports {
namespace {

std::string Stat(double v, double scale, int decimals) {
  return std::isfinite(v) ? fmt::format("{:.{}f}", v * scale, decimals) : std::string("–");
}

}  // namespace

std::string CrossPage(const std::vector<TrialEntry>& entries, const std::vector<std::string>& figure_files) {
  std::string page =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>Across trials · zmpkit report</title>\n"
      "<style>body{font-family:\"DejaVu Sans\",sans-serif;font-size:14px;margin:1.5em;color:#222}"
      "table{border-collapse:collapse;margin:0.5em 0 1.5em}th,td{border:1px solid #bbb;padding:3px 7px;text-align:right}"
      "th{background:#eee}td.text{text-align:left}img{max-width:100%;border:1px solid #ddd}"
      "figure{display:inline-block;margin:0.5em;vertical-align:top}</style>\n</head>\n<body>\n";
  page += "<p><a href=\"index.html\">← all trials</a></p>\n<h1>Across trials</h1>\n";
  std::size_t analysed = 0;
  for (const TrialEntry& e : entries) analysed += e.result.ok ? 1 : 0;
  page += fmt::format("<p>{} of {} trials analysed; the failed ones are left out of these numbers.</p>\n", analysed,
                      entries.size());
  page += "<table><tr><th class=\"text\">metric</th><th>trials</th><th>mean</th><th>SD</th><th>min</th><th>median</th>"
          "<th>max</th></tr>\n";
  const struct {
    const char* name;
    double TrialMetrics::*metric;
    double scale;
  } rows[] = {{"RMS error x [mm]", &TrialMetrics::rms_x_m, 1e3},
              {"RMS error y [mm]", &TrialMetrics::rms_y_m, 1e3},
              {"max error x [mm]", &TrialMetrics::max_x_m, 1e3},
              {"max error y [mm]", &TrialMetrics::max_y_m, 1e3},
              {"min margin [mm]", &TrialMetrics::min_margin_m, 1e3},
              {"outside polygon [s]", &TrialMetrics::outside_time_s, 1.0},
              {"near-zero force masked [s]", &TrialMetrics::near_zero_force_time_s, 1.0},
              {"duration [s]", &TrialMetrics::duration_s, 1.0},
              {"steps", &TrialMetrics::steps, 1.0}};
  for (const auto& row : rows) {
    std::vector<double> v;
    for (const TrialEntry& e : entries) {
      const double x = e.result.metrics.*row.metric;
      if (e.result.ok && std::isfinite(x)) v.push_back(x);
    }
    double mean = kNaN, sd = kNaN, median = kNaN, lo = kNaN, hi = kNaN;
    if (!v.empty()) {
      std::sort(v.begin(), v.end());
      double sum = 0.0;
      for (double x : v) sum += x;
      mean = sum / static_cast<double>(v.size());
      double sq = 0.0;
      for (double x : v) sq += (x - mean) * (x - mean);
      sd = v.size() >= 2 ? std::sqrt(sq / static_cast<double>(v.size() - 1)) : kNaN;
      const std::size_t n = v.size();
      median = n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
      lo = v.front();
      hi = v.back();
    }
    page += fmt::format("<tr><td class=\"text\">{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
                        row.name, v.size(), Stat(mean, row.scale, 3), Stat(sd, row.scale, 3), Stat(lo, row.scale, 3),
                        Stat(median, row.scale, 3), Stat(hi, row.scale, 3));
  }
  page += "</table>\n<p>SD over trials is the sample SD (n − 1); the step curves' SD is over all steps.</p>\n";
  for (const std::string& file : figure_files) {
    page += fmt::format("<figure><a href=\"{0}\"><img src=\"{0}\" alt=\"{0}\"></a><figcaption>{0}</figcaption></figure>\n",
                        EscapeHtml(file));
  }
  page += "</body>\n</html>\n";
  return page;
}

}  // namespace zmpkit::reports
