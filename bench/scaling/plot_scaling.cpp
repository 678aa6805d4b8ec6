// ogmp_plot_scaling CSV SVG: the scaling sweep of bench/scaling/run_scaling.sh as a line plot,
// one panel per robot, env steps/s against log2(env count), one line per thread count.
// CSV columns: robot,envs,threads,env_steps_per_s,... (the header names them).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "report/svg_plot.hpp"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: ogmp_plot_scaling SWEEP.csv OUT.svg\n");
    return 2;
  }
  std::ifstream in(argv[1]);
  if (!in) {
    std::fprintf(stderr, "ogmp_plot_scaling: cannot read '%s'\n", argv[1]);
    return 1;
  }
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  {
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) header.push_back(c);
  }
  auto column = [&](const std::string& name) {
    for (size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return static_cast<int>(i);
    std::fprintf(stderr, "ogmp_plot_scaling: '%s' has no column '%s'\n", argv[1], name.c_str());
    std::exit(1);
  };
  const int c_robot = column("robot"), c_envs = column("envs"), c_threads = column("threads"),
            c_rate = column("env_steps_per_s");
  std::map<std::string, std::map<int, ogmp::report::Series>> panels;  // robot -> threads -> series
  std::vector<std::string> order;
  int row = 1;
  while (std::getline(in, line)) {
    ++row;
    if (line.empty()) continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    if (cells.size() < header.size()) {
      std::fprintf(stderr, "ogmp_plot_scaling: '%s' row %d has %zu cells, the header %zu\n",
                   argv[1], row, cells.size(), header.size());
      return 1;
    }
    const std::string& robot = cells[static_cast<size_t>(c_robot)];
    if (!panels.count(robot)) order.push_back(robot);
    const int threads = std::stoi(cells[static_cast<size_t>(c_threads)]);
    ogmp::report::Series& s = panels[robot][threads];
    s.name = std::to_string(threads) + (threads == 1 ? " thread" : " threads");
    s.x.push_back(std::log2(std::stod(cells[static_cast<size_t>(c_envs)])));
    s.y.push_back(std::stod(cells[static_cast<size_t>(c_rate)]));
  }
  std::vector<ogmp::report::LinePanel> out;
  for (const std::string& robot : order) {
    ogmp::report::LinePanel p;
    p.ylabel = robot + ": env steps/s";
    for (auto& [threads, s] : panels[robot]) p.series.push_back(s);
    out.push_back(p);
  }
  std::ofstream svg(argv[2]);
  svg << ogmp::report::line_plot_svg(
      "WorldPool throughput against env count and threads (2-core EPYC)", "log2(env count)", out);
  if (!svg) {
    std::fprintf(stderr, "ogmp_plot_scaling: cannot write '%s'\n", argv[2]);
    return 1;
  }
  return 0;
}
