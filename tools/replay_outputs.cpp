#include "tools/replay_outputs.hpp"

#include <unistd.h>

#include <cstdio>
#include <filesystem>

#include "common/error.hpp"
#include "viewer/replay_images.hpp"
#include "viewer/replay_page.hpp"

namespace ogmp::tools {

namespace fs = std::filesystem;

void add_replay_output_flags(CLI::App& cmd, ReplayOutputs& out, bool html_flag) {
  if (html_flag)
    cmd.add_option("--html", out.html,
                   "Write a self-contained 3-D replay page (three.js inlined) to this file");
  cmd.add_option("--keyframes", out.keyframes,
                 "Number of moments in the keyframe strip (with --png)");
  cmd.add_option("--png", out.png,
                 "Write the keyframe strip, rendered in headless Chromium, to this PNG");
  cmd.add_option("--video", out.video,
                 "Write a video of the replay to this MP4 (headless Chromium + ffmpeg)");
  cmd.add_option("--video-fps", out.video_fps, "Frames per second of --video")
      ->capture_default_str();
  cmd.add_option("--camera", out.camera,
                 "Camera of the pictures: fixed (whole episode in view) or follow (the robot)")
      ->check(CLI::IsMember({"fixed", "follow"}))
      ->capture_default_str();
  cmd.add_option("--size", out.width,
                 "Width in pixels of one keyframe or video frame (height 5/6 of it)")
      ->capture_default_str();
}

void check_replay_outputs(const ReplayOutputs& out) {
  if (out.keyframes > 0 && out.png.empty())
    throw Error("--keyframes N needs --png FILE.png to write the strip to");
  if (!out.png.empty() && out.keyframes < 1)
    throw Error("--png needs --keyframes N (N >= 1 moments)");
  if (out.width < 64 || out.width > 4096)
    throw Error("--size must be between 64 and 4096 pixels, got " + std::to_string(out.width));
  if (!out.video.empty() && viewer::find_ffmpeg().empty()) {
    throw Error("--video needs ffmpeg, which is not installed: apt-get install ffmpeg");
  }
  if (out.any())
    (void)viewer::load_three_js();  // fails now, with how to install it, not after the episode
}

void write_replay_outputs(const nlohmann::json& replay, const ReplayOutputs& out) {
  if (!out.any()) return;
  fs::path page = out.html;
  fs::path scratch;
  if (page.empty()) {
    std::string pattern = (fs::temp_directory_path() / "ogmp-replay-XXXXXX").string();
    if (!mkdtemp(pattern.data()))
      throw Error("cannot create a temporary folder for the replay page");
    scratch = pattern;
    page = scratch / "replay.html";
  }
  try {
    viewer::write_replay_page(replay, page);
    if (!out.html.empty())
      std::printf("Wrote %s (open it in a browser; it needs no network)\n", out.html.c_str());
    viewer::PictureOptions options;
    options.width = out.width;
    options.height = out.width * 5 / 6;
    options.camera = out.camera;
    if (!out.png.empty()) {
      viewer::write_keyframe_strip(replay, page, out.keyframes, out.png, options);
      std::printf("Wrote %s (%d keyframes)\n", out.png.c_str(), out.keyframes);
    }
    if (!out.video.empty()) {
      viewer::write_video(replay, page, out.video_fps, out.video, options);
      std::printf("Wrote %s\n", out.video.c_str());
    }
  } catch (...) {
    if (!scratch.empty()) fs::remove_all(scratch);
    throw;
  }
  if (!scratch.empty()) fs::remove_all(scratch);
}

}  // namespace ogmp::tools
