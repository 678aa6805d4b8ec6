#include "report/metrics_csv.hpp"

#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "common/error.hpp"
#include "common/files.hpp"

namespace ogmp::report {

MetricColumns read_metrics_csv(const std::filesystem::path& file) {
  if (!std::filesystem::exists(file))
    throw Error("no metrics file '" + file.string() + "' (not a run directory?)");
  std::istringstream in(read_file(file));
  std::string line;
  if (!std::getline(in, line) || line.empty())
    throw Error("'" + file.string() + "' is empty: no header");
  std::vector<std::string> cols;
  std::stringstream hs(line);
  for (std::string c; std::getline(hs, c, ',');) cols.push_back(c);
  MetricColumns data;
  data.names = cols;
  for (const auto& c : cols) data.values[c];
  for (int line_no = 2; std::getline(in, line); ++line_no) {
    if (line.empty()) continue;
    std::stringstream rs(line);
    size_t i = 0;
    for (std::string v; std::getline(rs, v, ','); ++i) {
      char* end = nullptr;
      const double x = i < cols.size() ? std::strtod(v.c_str(), &end) : 0.0;
      if (i >= cols.size() || end == v.c_str() || *end != '\0') {
        throw Error("'" + file.string() + "':" + std::to_string(line_no) + ": " +
                    (i >= cols.size() ? "more values than the header's " +
                                            std::to_string(cols.size()) + " columns"
                                      : "'" + v + "' in column '" + cols[i] + "' is not a number"));
      }
      data.values[cols[i]].push_back(x);
    }
    if (i != cols.size()) {
      throw Error("'" + file.string() + "':" + std::to_string(line_no) + ": " + std::to_string(i) +
                  " values, the header has " + std::to_string(cols.size()) + " columns");
    }
  }
  return data;
}

MetricColumns read_run_metrics(const std::string& run, const std::string& x,
                               const std::string& verb) {
  if (!std::filesystem::is_directory(run))
    throw Error(verb + ": '" + run + "' is not a run directory");
  MetricColumns data = read_metrics_csv(std::filesystem::path(run) / "metrics.csv");
  if (!data.has(x)) {
    throw Error(verb + ": '" + run + "/metrics.csv' has no column '" + x +
                "' for --x (try env_steps or iteration)");
  }
  return data;
}

std::vector<std::string> default_metric_columns(const MetricColumns& data) {
  std::vector<std::string> metrics;
  for (const auto& name : data.names) {
    if (name == "mean_return" || name == "mean_length" || name.rfind("episode/", 0) == 0)
      metrics.push_back(name);
  }
  return metrics;
}

}  // namespace ogmp::report
