// The report's HTML pages. Every string from outside (trial names and paths, file names, channel
// and series names, messages) goes through EscapeHtml; the pages load nothing from the network
// (CSS and the table sorter are inline), so the site works offline from any folder.

#include <cmath>

#include <fmt/format.h>

#include "zmpkit/reports/html.h"
#include "zmpkit/reports/report.h"

namespace zmpkit::reports {
namespace {

constexpr const char* kStyle = R"(<style>
body{font-family:"DejaVu Sans",sans-serif;font-size:14px;margin:1.5em;color:#222}
table{border-collapse:collapse;margin:0.5em 0 1.5em}
th,td{border:1px solid #bbb;padding:3px 7px;text-align:right}
th{background:#eee;cursor:pointer;user-select:none}
td.text,th.text{text-align:left}
tr.failed td{background:#fde2e2}
tr.gate td{background:#fff3cd}
th[aria-sort=ascending]::after{content:" \25B2"}
th[aria-sort=descending]::after{content:" \25BC"}
pre{background:#f6f6f6;padding:0.6em;overflow-x:auto;white-space:pre-wrap}
figure{display:inline-block;margin:0.5em;vertical-align:top}
img{max-width:100%;border:1px solid #ddd}
.bad{color:#b00020;font-weight:bold}
.good{color:#1b6e20}
</style>)";

// Click a header to sort by its column; again to reverse. Numeric columns sort by each cell's
// data-v (SI units); an empty data-v (undefined, NaN) sorts last both ways.
constexpr const char* kSorter = R"(<script>
(function () {
  var table = document.getElementById("trials");
  var heads = table.tHead.rows[0].cells;
  function key(row, col, numeric) {
    var cell = row.cells[col];
    var v = cell.getAttribute("data-v");
    if (v === null) v = cell.textContent;
    if (!numeric) return v.toLowerCase();
    var x = parseFloat(v);
    return isNaN(x) ? null : x;
  }
  function sortBy(col) {
    var head = heads[col];
    var numeric = head.getAttribute("data-type") === "number";
    var ascending = head.getAttribute("aria-sort") !== "ascending";
    for (var i = 0; i < heads.length; i++) heads[i].removeAttribute("aria-sort");
    head.setAttribute("aria-sort", ascending ? "ascending" : "descending");
    var body = table.tBodies[0];
    var rows = Array.prototype.slice.call(body.rows);
    rows.sort(function (a, b) {
      var ka = key(a, col, numeric), kb = key(b, col, numeric);
      if (ka === null || kb === null) return (ka === null) - (kb === null);
      var c = numeric ? ka - kb : ka.localeCompare(kb);
      return ascending ? c : -c;
    });
    rows.forEach(function (row) { body.appendChild(row); });
  }
  for (var i = 0; i < heads.length; i++) {
    heads[i].addEventListener("click", sortBy.bind(null, i));
  }
})();
</script>)";

std::string Head(const std::string& title) {
  return fmt::format("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{}</title>\n{}\n</head>\n<body>\n",
                     EscapeHtml(title), kStyle);
}

// A number for a table cell: the SI value times `scale`, or an empty cell for NaN.
std::string Cell(double value, double scale, int decimals) {
  if (!std::isfinite(value)) return "<td data-v=\"\">–</td>";
  return fmt::format("<td data-v=\"{:.9g}\">{:.{}f}</td>", value, value * scale, decimals);
}

std::string Text(const std::string& text) { return "<td class=\"text\">" + EscapeHtml(text) + "</td>"; }

std::string Number(double value, int decimals) {
  return std::isfinite(value) ? fmt::format("{:.{}f}", value, decimals) : std::string("–");
}

std::string GateSummary(const TrialEntry& e) {
  if (!e.result.ok) return "not evaluated";
  if (e.gates.empty()) return "none";
  if (e.gates_passed) return "passed";
  std::string failed;
  for (const GateResult& g : e.gates) {
    if (!g.passed) failed += (failed.empty() ? "" : ", ") + g.gate;
  }
  return "failed: " + failed;
}

std::string GateLimitText(const GateResult& g) {
  if (g.gate == "mass_check") return "vertical force balance within 1 ± 0.05";
  if (g.gate == "min_margin_m") return fmt::format("≥ {:g} m", g.limit);
  return fmt::format("≤ {:g}", g.limit);
}

}  // namespace

std::string IndexPage(const Batch& batch, const std::vector<TrialEntry>& entries, const ReportSummary& summary) {
  std::string page = Head("zmpkit report");
  page += "<h1>zmpkit report</h1>\n";
  page += fmt::format("<p id=\"summary\">{} trials: {} analysed, <span class=\"{}\">{} failed</span>",
                      summary.trials, summary.trials - summary.failed, summary.failed > 0 ? "bad" : "good",
                      summary.failed);
  if (batch.gates.any()) {
    page += fmt::format(", <span class=\"{}\">{} failed a quality gate</span>", summary.gate_failed > 0 ? "bad" : "good",
                        summary.gate_failed);
  } else {
    page += ", no quality gates";
  }
  page += ".</p>\n";
  if (!batch.source.empty()) page += "<p>Batch file: <code>" + EscapeHtml(batch.source) + "</code></p>\n";
  page += "<p><a href=\"cross.html\">Across trials: distributions and step-normalized ZMP</a> · "
          "<a href=\"metrics.csv\">metrics.csv</a> · <a href=\"metrics.json\">metrics.json</a></p>\n";
  page += "<p>Click a column's header to sort by it (again to reverse; undefined values last). Errors are "
          "zmp_full − zmp_actual; the margin and outside time are zmp_actual's in the support polygon.</p>\n";
  page += "<table id=\"trials\">\n<thead><tr>"
          "<th class=\"text\" data-type=\"text\">trial</th>"
          "<th class=\"text\" data-type=\"text\">status</th>"
          "<th data-type=\"number\">duration [s]</th>"
          "<th data-type=\"number\">steps</th>"
          "<th data-type=\"number\">RMS x [mm]</th>"
          "<th data-type=\"number\">RMS y [mm]</th>"
          "<th data-type=\"number\">max x [mm]</th>"
          "<th data-type=\"number\">max y [mm]</th>"
          "<th data-type=\"number\">min margin [mm]</th>"
          "<th data-type=\"number\">outside polygon [s]</th>"
          "<th data-type=\"number\">near-zero force masked [s]</th>"
          "<th data-type=\"number\">mass check (ΣF<sub>z</sub>/mg)</th>"
          "<th class=\"text\" data-type=\"text\">gates</th>"
          "</tr></thead>\n<tbody>\n";
  for (const TrialEntry& e : entries) {
    const TrialResult& r = e.result;
    const TrialMetrics& m = r.metrics;
    const char* row_class = !r.ok ? " class=\"failed\"" : (!e.gates_passed ? " class=\"gate\"" : "");
    page += fmt::format("<tr{}><td class=\"text\" data-v=\"{}\"><a href=\"trials/{}/index.html\">{}</a></td>", row_class,
                        EscapeHtml(r.name), EscapeHtml(r.id), EscapeHtml(r.name));
    page += r.ok ? Text("ok") : Text("failed: " + r.error);
    page += Cell(m.duration_s, 1.0, 2) + Cell(m.steps, 1.0, 0) + Cell(m.rms_x_m, 1e3, 2) + Cell(m.rms_y_m, 1e3, 2) +
            Cell(m.max_x_m, 1e3, 2) + Cell(m.max_y_m, 1e3, 2) + Cell(m.min_margin_m, 1e3, 1) +
            Cell(m.outside_time_s, 1.0, 3) + Cell(m.near_zero_force_time_s, 1.0, 3);
    if (r.ok && std::isfinite(m.mass_ratio)) {
      page += fmt::format("<td data-v=\"{:.9g}\">{} ({:.3f})</td>", m.mass_ratio, m.mass_ok ? "ok" : "FAILED", m.mass_ratio);
    } else {
      page += "<td data-v=\"\">–</td>";
    }
    page += Text(GateSummary(e)) + "</tr>\n";
  }
  page += "</tbody>\n</table>\n";
  page += kSorter;
  page += "\n</body>\n</html>\n";
  return page;
}

std::string TrialPage(const Batch& batch, const TrialEntry& e) {
  const TrialResult& r = e.result;
  const TrialMetrics& m = r.metrics;
  std::string page = Head(r.name + " · zmpkit report");
  page += "<p><a href=\"../../index.html\">← all trials</a> · <a href=\"../../cross.html\">across trials</a></p>\n";
  page += "<h1>" + EscapeHtml(r.name) + "</h1>\n";
  page += "<p>Trial: <code>" + EscapeHtml(r.path) + "</code>";
  if (r.samples > 0) page += fmt::format(" · {} samples at {} Hz", r.samples, Number(r.rate_hz, 1));
  page += "</p>\n";
  if (!r.ok) {
    page += "<p class=\"bad\" id=\"error\">Failed: " + EscapeHtml(r.error) + "</p>\n";
  }
  page += "<h2>Metrics</h2>\n<table>\n";
  const auto row = [&](const std::string& name, const std::string& value) {
    page += "<tr><td class=\"text\">" + name + "</td><td>" + value + "</td></tr>\n";
  };
  row("duration [s]", Number(m.duration_s, 3));
  row("steps", Number(m.steps, 0));
  row("RMS error x / y, zmp_full − zmp_actual [mm]", Number(m.rms_x_m * 1e3, 2) + " / " + Number(m.rms_y_m * 1e3, 2));
  row("max error x / y [mm]", Number(m.max_x_m * 1e3, 2) + " / " + Number(m.max_y_m * 1e3, 2));
  row("minimum margin of zmp_actual [mm]", Number(m.min_margin_m * 1e3, 1));
  row("time zmp_actual outside the support polygon [s]", Number(m.outside_time_s, 3));
  row("time masked for near-zero force, summed over feet [s]", Number(m.near_zero_force_time_s, 3));
  row("mass check: vertical force balance", r.ok ? fmt::format("{} ({})", m.mass_ok ? "ok" : "FAILED", Number(m.mass_ratio, 3)) : "–");
  page += "</table>\n";
  page += "<h2>Quality gates</h2>\n";
  if (!batch.gates.any()) {
    page += "<p>The batch sets no quality gates.</p>\n";
  } else if (!r.ok) {
    page += "<p>Not evaluated: the trial failed.</p>\n";
  } else {
    page += "<table><tr><th class=\"text\">gate</th><th>limit</th><th>value</th><th class=\"text\">result</th></tr>\n";
    for (const GateResult& g : e.gates) {
      page += fmt::format("<tr><td class=\"text\">{}</td><td>{}</td><td>{}</td><td class=\"text {}\">{}</td></tr>\n",
                          EscapeHtml(g.gate), EscapeHtml(GateLimitText(g)), Number(g.value, 4),
                          g.passed ? "good" : "bad", g.passed ? "passed" : "FAILED");
    }
    page += "</table>\n";
  }
  if (!r.figures.empty()) {
    page += "<h2>Figures</h2>\n";
    for (const std::string& file : r.figures) {
      page += fmt::format("<figure><a href=\"{0}\"><img src=\"{0}\" alt=\"{0}\"></a><figcaption>{0}</figcaption></figure>\n",
                          EscapeHtml(file));
    }
  }
  if (!r.comparisons.empty()) {
    page += "<h2>Comparisons (whole trial)</h2>\n<table><tr><th class=\"text\">a</th><th class=\"text\">b</th>"
            "<th>RMS x [mm]</th><th>RMS y [mm]</th><th>RMS planar [mm]</th><th>max x [mm]</th><th>max y [mm]</th>"
            "<th>bias x [mm]</th><th>bias y [mm]</th><th>samples</th></tr>\n";
    for (const ComparisonRow& c : r.comparisons) {
      page += "<tr>" + Text(c.a) + Text(c.b) + Cell(c.rms_x_m, 1e3, 2) + Cell(c.rms_y_m, 1e3, 2) +
              Cell(c.rms_planar_m, 1e3, 2) + Cell(c.max_x_m, 1e3, 2) + Cell(c.max_y_m, 1e3, 2) +
              Cell(c.bias_x_m, 1e3, 2) + Cell(c.bias_y_m, 1e3, 2) + Cell(c.samples, 1.0, 0) + "</tr>\n";
    }
    page += "</table>\n";
  }
  if (!r.sanity.empty()) {
    page += "<h2>Sanity checks</h2>\n<table><tr><th class=\"text\">check</th><th class=\"text\">result</th><th>value</th>"
            "<th class=\"text\">what</th></tr>\n";
    for (const SanityRow& s : r.sanity) {
      page += "<tr>" + Text(s.name) + Text(s.passed ? "ok" : "FAILED") + Cell(s.value, 1.0, 4) + Text(s.detail) + "</tr>\n";
    }
    page += "</table>\n";
  }
  if (r.ok) {
    page += fmt::format("<h2>Contact events ({})</h2>\n", r.events.size());
    if (!r.events.empty()) {
      page += "<table><tr><th class=\"text\">foot</th><th class=\"text\">event</th><th>t [s]</th></tr>\n";
      for (const EventRow& ev : r.events) page += "<tr>" + Text(ev.foot) + Text(ev.kind) + Cell(ev.t_s, 1.0, 4) + "</tr>\n";
      page += "</table>\n";
    }
    page += fmt::format("<h2>Masked and flagged intervals ({})</h2>\n", r.intervals.size());
    if (!r.intervals.empty()) {
      page += "<table><tr><th class=\"text\">series</th><th class=\"text\">cause</th><th>from [s]</th><th>to [s]</th>"
              "<th>worst</th></tr>\n";
      for (const IntervalRow& i : r.intervals) {
        page += "<tr>" + Text(i.series) + Text(i.cause) + Cell(i.t_begin_s, 1.0, 4) + Cell(i.t_end_s, 1.0, 4) +
                Cell(i.worst, 1.0, 4) + "</tr>\n";
      }
      page += "</table>\n<p>worst: the least |F<sub>z</sub>| [N] for near_zero_force, the largest speed [m/s] for "
              "jump, the largest distance [m] outside for outside_sole and outside_support.</p>\n";
    }
  }
  page += fmt::format("<h2>Warnings and notes of the import and analysis ({})</h2>\n", r.diagnostics.size());
  if (!r.diagnostics.empty()) {
    page += "<pre id=\"diagnostics\">";
    for (const std::string& d : r.diagnostics) page += EscapeHtml(d) + "\n";
    page += "</pre>\n";
  }
  if (!r.import_report.empty()) page += "<h2>Import report</h2>\n<pre>" + EscapeHtml(r.import_report) + "</pre>\n";
  page += "</body>\n</html>\n";
  return page;
}

}  // namespace zmpkit::reports
