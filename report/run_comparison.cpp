#include "report/run_comparison.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "common/error.hpp"
#include "report/metrics_csv.hpp"

namespace ogmp::report {
namespace {

struct Cell {
  bool reached = false;
  double x = 0;               // the x of the row nearest to the budget
  int rows = 0;               // rows averaged (fewer than the window at a run's start)
  std::vector<double> means;  // per metric; NaN where the run has no such column
};

std::string number(double v) {
  if (std::isnan(v)) return "-";
  char buf[32];
  // Counts (iterations, env steps) exactly; means to four significant digits.
  if (v == std::floor(v) && std::abs(v) < 1e15)
    std::snprintf(buf, sizeof(buf), "%.0f", v);
  else
    std::snprintf(buf, sizeof(buf), "%.4g", v);
  return buf;
}

// The budget's row in one run: nearest x (the earlier on a tie). Beyond the run's range by more
// than half its last step and 1 % of the budget (budgets are often written rounded), the run did
// not reach it.
Cell cell_at(const MetricColumns& data, const std::string& x_name, double at, int window,
             const std::vector<std::string>& metrics) {
  Cell c;
  const std::vector<double>& xs = data.at(x_name);  // not empty: compare() checks
  const double step = xs.size() > 1 ? xs[xs.size() - 1] - xs[xs.size() - 2] : 0.0;
  const double slack = std::max(0.5 * step, 0.01 * std::abs(at));
  if (at > xs.back() + slack || at < xs.front() - slack) return c;
  size_t best = 0;
  for (size_t i = 1; i < xs.size(); ++i) {
    if (std::abs(xs[i] - at) < std::abs(xs[best] - at)) best = i;
  }
  const size_t first =
      best + 1 >= static_cast<size_t>(window) ? best + 1 - static_cast<size_t>(window) : 0;
  c.reached = true;
  c.x = xs[best];
  c.rows = static_cast<int>(best + 1 - first);
  for (const auto& m : metrics) {
    if (!data.has(m)) {
      c.means.push_back(std::nan(""));
      continue;
    }
    const std::vector<double>& v = data.at(m);
    double sum = 0;
    for (size_t i = first; i <= best; ++i) sum += v[i];
    c.means.push_back(sum / c.rows);
  }
  return c;
}

}  // namespace

Comparison compare_runs(const ComparisonRequest& f) {
  if (f.runs.empty()) throw Error("compare: name at least one run directory");
  if (f.window < 1)
    throw Error("compare: --window must be at least 1 (got " + std::to_string(f.window) + ")");
  std::vector<MetricColumns> data;
  for (const auto& run : f.runs) {
    data.push_back(read_run_metrics(run, f.x, "compare"));
    if (data.back().at(f.x).empty())
      throw Error("compare: '" + run + "/metrics.csv' has no rows yet");
  }
  const std::vector<std::string> metrics =
      f.metrics.empty() ? default_metric_columns(data.front()) : f.metrics;
  for (const auto& m : metrics) {
    if (std::none_of(data.begin(), data.end(), [&](const MetricColumns& d) { return d.has(m); })) {
      throw Error("compare: no run has the metric '" + m + "'");
    }
  }
  std::vector<double> budgets = f.at;
  if (budgets.empty()) {
    double last = data.front().at(f.x).back();
    for (const auto& d : data) last = std::min(last, d.at(f.x).back());
    budgets.push_back(last);
  }

  std::ostringstream table, csv;
  table << "| " << f.x << " | run | row's " << f.x << " | rows |";
  csv << f.x << ",run,row_" << f.x << ",rows";
  for (const auto& m : metrics) {
    table << ' ' << m << " |";
    csv << ',' << m;
  }
  table << "\n|---|---|---|---|";
  for (size_t k = 0; k < metrics.size(); ++k) table << "---|";
  table << '\n';
  csv << '\n';
  for (double at : budgets) {
    for (size_t r = 0; r < f.runs.size(); ++r) {
      const Cell c = cell_at(data[r], f.x, at, f.window, metrics);
      table << "| " << number(at) << " | " << f.runs[r] << " | ";
      csv << number(at) << ',' << f.runs[r] << ',';
      if (!c.reached) {
        table << "not reached | |";
        for (size_t k = 0; k < metrics.size(); ++k) table << " |";
        csv << ",0" << std::string(metrics.size(), ',');
      } else {
        table << number(c.x) << " | " << c.rows << " |";
        csv << number(c.x) << ',' << c.rows;
        for (double v : c.means) {
          table << ' ' << number(v) << " |";
          csv << ',' << (std::isnan(v) ? "" : number(v));
        }
      }
      table << '\n';
      csv << '\n';
    }
  }
  return {table.str(), csv.str()};
}

}  // namespace ogmp::report
