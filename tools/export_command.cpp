// `ogmp export`: a run's inference policy as an ONNX model in Isaac Lab's convention, with a
// JSON sidecar for deployment code (interop/, docs/interop.md).
#include <cstdio>
#include <filesystem>
#include <memory>

#include "common/error.hpp"
#include "tools/commands.hpp"
#ifdef OGMP_HAVE_ONNX
#include "app/run_config.hpp"
#include "common/files.hpp"
#include "interop/policy_export.hpp"
#include "interop/run_deployment.hpp"
#include "rl/checkpoint.hpp"
#include "rl/policy.hpp"
#endif

namespace ogmp::tools {
namespace {

struct ExportFlags {
  std::string run, checkpoint, out;
};

void export_policy([[maybe_unused]] const ExportFlags& f) {
#ifndef OGMP_HAVE_ONNX
  throw Error(std::string("ogmp export: ") + kOnnxMissing);
#else
  const Config config = app::load_run_config(f.run);
  const std::filesystem::path ckpt =
      f.checkpoint.empty() ? rl::latest_checkpoint(f.run) : std::filesystem::path(f.checkpoint);
  // Where Isaac Lab's play script puts its export: exported/policy.onnx in the run.
  const std::filesystem::path out = f.out.empty()
                                        ? std::filesystem::path(f.run) / "exported" / "policy.onnx"
                                        : std::filesystem::path(f.out);
  if (out.has_parent_path()) std::filesystem::create_directories(out.parent_path());
  interop::export_checkpoint_onnx(ckpt, out);
  nlohmann::json sidecar = interop::deployment_json(
      interop::run_deployment_info(config, rl::read_policy_spec(rl::Checkpoint::read(ckpt))));
  sidecar["checkpoint"] = ckpt.string();
  std::filesystem::path json = out;
  json.replace_extension(".json");
  write_file_atomic(json, sidecar.dump(2) + "\n");
  std::printf("Wrote %s and %s\n", out.c_str(), json.c_str());
#endif
}

}  // namespace

void add_export_command(CLI::App& app) {
  auto flags = std::make_shared<ExportFlags>();
  CLI::App* cmd = app.add_subcommand(
      "export", "Export a run's policy as ONNX (Isaac Lab's convention) with a JSON sidecar");
  cmd->add_option("--run", flags->run, "Run directory written by `ogmp train`")->required();
  cmd->add_option("--checkpoint", flags->checkpoint, "Checkpoint file (default: the run's latest)");
  cmd->add_option("--out", flags->out,
                  "ONNX file to write (default: RUN/exported/policy.onnx); the sidecar goes beside "
                  "it as .json");
  cmd->callback([flags] { export_policy(*flags); });
}

}  // namespace ogmp::tools
