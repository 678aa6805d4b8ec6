#pragma once
// Each verb of the `ogmp` command registers itself on the CLI11 app from its own file.
#include <CLI/CLI.hpp>
#include <string>

namespace ogmp::tools {

// Checks of a count given on the command line, with a message that names the value and what is
// allowed (CLI11's PositiveNumber prints the double range up to 1.8e308 instead).
inline CLI::Validator at_least(long long lowest, const char* what) {
  return CLI::Validator(
      [lowest, what](std::string& text) -> std::string {
        long long v = 0;
        size_t used = 0;
        try {
          v = std::stoll(text, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (used != text.size() || used == 0) return "'" + text + "' is not a whole number";
        if (v < lowest) return text + " is not allowed: " + what;
        return {};
      },
      what);
}
inline CLI::Validator thread_count() {
  return at_least(0, "0 (all cores) or more threads");
}
inline CLI::Validator positive_count() {
  return at_least(1, "at least 1");
}

void add_train_command(CLI::App& app);
void add_eval_command(CLI::App& app);
void add_play_command(CLI::App& app);
void add_export_command(CLI::App& app);
// Why `ogmp export` and `--policy FILE.onnx` are unavailable in a build without interop/.
inline constexpr const char* kOnnxMissing =
    "this ogmp was built without ONNX support: install the Debian packages libonnx-dev and "
    "libprotobuf-dev "
    "(tools/bootstrap.sh lists them), then reconfigure and rebuild";
void add_plot_command(CLI::App& app);
void add_compare_command(CLI::App& app);
// `ogmp bench <what>`: returns the bench app so each benchmark file can add its sub-verb.
CLI::App& add_bench_command(CLI::App& app);
void add_bench_ppo_command(CLI::App& bench);
#ifdef OGMP_HAVE_ENGINE
void add_inspect_command(CLI::App& app);
void add_bench_engine_command(CLI::App& bench);
void add_bench_task_command(CLI::App& bench);
void add_bench_mujoco_command(CLI::App& bench);
void add_bench_all_command(CLI::App& bench);
#endif
#ifdef OGMP_HAVE_VIEWER
void add_view_command(CLI::App& app);
#endif

}  // namespace ogmp::tools
