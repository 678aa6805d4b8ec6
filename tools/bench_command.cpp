// `ogmp bench <what>`: throughput benchmarks; every compared figure is a ratio measured in one run.
#include "tools/commands.hpp"

namespace ogmp::tools {

CLI::App& add_bench_command(CLI::App& app) {
  CLI::App* bench =
      app.add_subcommand("bench", "Throughput benchmarks (ratios measured in one run)");
  bench->require_subcommand(1);
  return *bench;
}

}  // namespace ogmp::tools
