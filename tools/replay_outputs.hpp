#pragma once
// What `ogmp play` and `ogmp view` make of a replay recording: a self-contained HTML page, a
// keyframe strip PNG, a video. The flags are the same on both verbs.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <string>

namespace ogmp::tools {

struct ReplayOutputs {
  std::string html, png, video, camera = "fixed";
  int keyframes = 0;
  double video_fps = 10;
  int width = 480, height = 400;

  bool any() const { return !html.empty() || !png.empty() || !video.empty(); }
};

// Adds --keyframes, --png, --video, --video-fps, --camera and --size (and --html if html_flag;
// `ogmp view` names its page --out).
void add_replay_output_flags(CLI::App& cmd, ReplayOutputs& out, bool html_flag);

// Checks the combination before an episode is played (--keyframes needs --png and back).
void check_replay_outputs(const ReplayOutputs& out);

// Writes every output asked for; the page goes to a temporary file when only pictures are.
void write_replay_outputs(const nlohmann::json& replay, const ReplayOutputs& out);

}  // namespace ogmp::tools
