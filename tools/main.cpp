// ogmp: train, evaluate, benchmark and inspect multi-mode loco-manipulation policies.
#include <cstdio>
#include <exception>
#include <string>

#include "common/error.hpp"
#include "tools/commands.hpp"

namespace {

// CLI11 reports a mistyped verb only as "A subcommand is required": find the first word that
// names no verb where one is required, so the error can name it.
std::string unknown_verb(CLI::App& app, int argc, char** argv, std::string& verbs,
                         std::string& where) {
  CLI::App* level = &app;
  where = "ogmp";
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.empty() || arg[0] == '-' || level->get_require_subcommand_min() == 0) return "";
    CLI::App* next = nullptr;
    verbs.clear();
    for (CLI::App* sub : level->get_subcommands([](CLI::App*) { return true; })) {
      if (sub->check_name(arg)) next = sub;
      verbs += (verbs.empty() ? "" : ", ") + sub->get_name();
    }
    if (next == nullptr) return arg;
    level = next;
    where += " " + arg;
  }
  return "";
}

}  // namespace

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
#ifdef OGMP_HAVE_VIEWER
  ogmp::tools::add_view_command(app);
#endif
  std::string verbs, where;
  if (const std::string verb = unknown_verb(app, argc, argv, verbs, where); !verb.empty()) {
    std::fprintf(stderr, "ogmp: error: '%s' is not a verb of `%s` (verbs: %s); see `%s --help`\n",
                 verb.c_str(), where.c_str(), verbs.c_str(), where.c_str());
    return static_cast<int>(CLI::ExitCodes::ExtrasError);
  }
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
