#pragma once
// Reads metrics.csv (written by app::MetricsLog, one row per iteration) back as columns: for the
// learning curves, `ogmp plot` and `ogmp compare`.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace ogmp::report {

// metrics.csv as columns, one value per iteration each, names in the header's order.
struct MetricColumns {
  std::vector<std::string> names;
  std::map<std::string, std::vector<double>> values;
  bool has(const std::string& name) const { return values.count(name) != 0; }
  const std::vector<double>& at(const std::string& name) const { return values.at(name); }
};
// A missing file or a malformed row throws ogmp::Error naming the file and line.
MetricColumns read_metrics_csv(const std::filesystem::path& file);
// A run directory's metrics.csv for the verbs that read several runs: it must have the column
// `x` of their x axis; errors start with `verb`.
MetricColumns read_run_metrics(const std::string& run, const std::string& x,
                               const std::string& verb);
// The columns shown when none are named: mean_return, mean_length and every episode/* metric.
std::vector<std::string> default_metric_columns(const MetricColumns& data);

}  // namespace ogmp::report
