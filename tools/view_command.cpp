// `ogmp view`: a recorded episode (`ogmp play --record`) as a self-contained 3-D replay page,
// a keyframe strip or a video, without the policy or the simulator.
#include <cstdio>
#include <memory>

#include "common/error.hpp"
#include "tools/commands.hpp"
#include "tools/replay_outputs.hpp"
#include "viewer/replay_file.hpp"

namespace ogmp::tools {
namespace {

struct ViewFlags {
  std::string recording, robot;
  ReplayOutputs outputs;
};

void view(const ViewFlags& f) {
  check_replay_outputs(f.outputs);
  if (!f.outputs.any())
    throw Error(
        "nothing to write: give --out FILE.html, --keyframes N --png FILE.png or --video FILE.mp4");
  const nlohmann::json replay = viewer::load_replay(f.recording);
  viewer::check_replay_robot(replay, f.robot, f.recording);
  write_replay_outputs(replay, f.outputs);
}

}  // namespace

void add_view_command(CLI::App& app) {
  auto flags = std::make_shared<ViewFlags>();
  CLI::App* cmd = app.add_subcommand(
      "view", "Turn a recorded episode into a 3-D replay page, keyframes or a video");
  cmd->add_option("recording", flags->recording,
                  "Episode recorded by `ogmp play --record FILE.json`")
      ->required();
  cmd->add_option("--out", flags->outputs.html,
                  "Write the self-contained replay page (three.js inlined) to this HTML file");
  cmd->add_option("--robot", flags->robot, "Refuse a recording of any other robot");
  add_replay_output_flags(*cmd, flags->outputs, /*html_flag=*/false);
  cmd->callback([flags] { view(*flags); });
}

}  // namespace ogmp::tools
