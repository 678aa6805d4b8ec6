// ogmp: train, evaluate, benchmark and inspect multi-mode loco-manipulation policies.
#include <cstdio>
#include <exception>

#include "common/error.hpp"
#include "tools/commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "ogmp - Preferenced Oracle Guided Multi-mode Policies: batched Bullet simulation, "
      "hybrid-automaton oracles and PPO, on CPUs."};
  app.require_subcommand(1);
  app.set_version_flag("--version", "ogmp 0.1.0");
  ogmp::tools::add_train_command(app);
  ogmp::tools::add_eval_command(app);
  ogmp::tools::add_play_command(app);
  ogmp::tools::add_export_command(app);
  ogmp::tools::add_plot_command(app);
  ogmp::tools::add_compare_command(app);
  [[maybe_unused]] CLI::App& bench = ogmp::tools::add_bench_command(app);
  ogmp::tools::add_bench_ppo_command(bench);
#ifdef OGMP_HAVE_ENGINE
  ogmp::tools::add_inspect_command(app);
  ogmp::tools::add_bench_engine_command(bench);
  ogmp::tools::add_bench_task_command(bench);
  ogmp::tools::add_bench_mujoco_command(bench);
  ogmp::tools::add_bench_all_command(bench);
#endif
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const ogmp::Error& e) {
    std::fprintf(stderr, "ogmp: error: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ogmp: unexpected error: %s\n", e.what());
    return 1;
  }
  return 0;
}
