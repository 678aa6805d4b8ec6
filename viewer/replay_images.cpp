#include "viewer/replay_images.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "common/error.hpp"
#include "viewer/headless_browser.hpp"
#include "viewer/png_image.hpp"

namespace ogmp::viewer {
namespace {

namespace fs = std::filesystem;

// A scratch folder for the screenshots, removed when done.
struct ScratchDir {
  fs::path path;
  ScratchDir() {
    std::string pattern = (fs::temp_directory_path() / "ogmp-frames-XXXXXX").string();
    if (!mkdtemp(pattern.data())) throw Error("cannot create a temporary folder for screenshots");
    path = pattern;
  }
  ~ScratchDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

std::string hash_for(double t, const PictureOptions& o, bool label) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "t=%.4f", t);
  return std::string(buf) + "&camera=" + o.camera + "&ui=0" + (label ? "&label=1" : "");
}

void check_page(const std::string& dom, const fs::path& page) {
  if (const std::string problems = replay_page_problems(dom); !problems.empty()) {
    throw Error("the replay page '" + page.string() + "' failed in Chromium: " + problems);
  }
}

double duration(const nlohmann::json& replay) {
  return replay["frames"].back().value("t", 0.0);
}

}  // namespace

std::vector<double> keyframe_times(const nlohmann::json& replay, int n) {
  if (n < 1) throw Error("--keyframes must be at least 1, got " + std::to_string(n));
  const double t0 = replay["frames"].front().value("t", 0.0), t1 = duration(replay);
  std::vector<double> times;
  for (int k = 0; k < n; ++k) times.push_back(n == 1 ? t0 : t0 + (t1 - t0) * k / (n - 1));
  return times;
}

void write_keyframe_strip(const nlohmann::json& replay, const fs::path& page, int n,
                          const fs::path& png, const PictureOptions& o) {
  const std::vector<double> times = keyframe_times(replay, n);
  ScratchDir dir;
  std::vector<RgbImage> shots;
  for (size_t k = 0; k < times.size(); ++k) {
    const fs::path shot = dir.path / ("keyframe_" + std::to_string(k) + ".png");
    check_page(screenshot(page, hash_for(times[k], o, true), o.width, o.height, shot), page);
    shots.push_back(read_png(shot));
  }
  write_png(png, side_by_side(shots, 4));
}

fs::path find_ffmpeg() {
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/bin:/bin";
  size_t start = 0;
  while (start <= dirs.size()) {
    const size_t end = dirs.find(':', start);
    const fs::path candidate = fs::path(dirs.substr(start, end - start)) / "ffmpeg";
    if (access(candidate.c_str(), X_OK) == 0) return candidate;
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return {};
}

void write_video(const nlohmann::json& replay, const fs::path& page, double fps,
                 const fs::path& mp4, const PictureOptions& o) {
  const fs::path ffmpeg = find_ffmpeg();
  if (ffmpeg.empty())
    throw Error("--video needs ffmpeg, which is not installed: apt-get install ffmpeg");
  if (!(fps > 0)) throw Error("--video-fps must be positive");
  ScratchDir dir;
  const int frames = std::max(1, int(std::floor(duration(replay) * fps)) + 1);
  char name[64];
  for (int k = 0; k < frames; ++k) {
    std::snprintf(name, sizeof name, "frame_%05d.png", k);
    check_page(screenshot(page, hash_for(k / fps, o, false), o.width, o.height, dir.path / name),
               page);
  }
  // Even sizes for yuv420p; the arguments are ours (no user text but the output path, quoted).
  const std::string out = fs::absolute(mp4).string();
  if (out.find('\'') != std::string::npos)
    throw Error("--video path must not contain a single quote: " + out);
  // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "'" + std::string.
  std::string cmd = "'";
  cmd += ffmpeg.string();
  cmd += "' -y -loglevel error -framerate " + std::to_string(fps) + " -i '";
  cmd += (dir.path / "frame_%05d.png").string();
  cmd += "' -vf 'scale=trunc(iw/2)*2:trunc(ih/2)*2' -c:v libx264 -pix_fmt yuv420p '";
  cmd += out;
  cmd += "'";
  if (std::system(cmd.c_str()) != 0) throw Error("ffmpeg failed to write '" + out + "'");
}

}  // namespace ogmp::viewer
