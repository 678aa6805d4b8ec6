#pragma once
// Pictures of a replay page, taken in headless Chromium: a keyframe strip (N moments side by
// side, as the paper's Fig. 3) and a video through ffmpeg.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace ogmp::viewer {

struct PictureOptions {
  int width = 480, height = 400;  // one keyframe or video frame, pixels
  std::string camera = "fixed";   // "fixed" (the whole episode in view) or "follow"
};

// N moments spread evenly over the episode, first frame to last, in seconds.
std::vector<double> keyframe_times(const nlohmann::json& replay, int n);

// Screenshots `page` (a replay page of `replay`) at keyframe_times and writes them side by side
// to `png` (the PNG codec of png_image.hpp; no ImageMagick needed).
void write_keyframe_strip(const nlohmann::json& replay, const std::filesystem::path& page, int n,
                          const std::filesystem::path& png, const PictureOptions& options = {});

// Screenshots `page` at `fps` frames per second and encodes them with ffmpeg (H.264) into `mp4`;
// throws ogmp::Error saying how to install ffmpeg where it is missing (before any screenshot).
void write_video(const nlohmann::json& replay, const std::filesystem::path& page, double fps,
                 const std::filesystem::path& mp4, const PictureOptions& options = {});

// The ffmpeg on PATH, or an empty path.
std::filesystem::path find_ffmpeg();

}  // namespace ogmp::viewer
