// The replay page as a person sees it: `ogmp play --html` on the committed Berkeley Humanoid
// soccer-kick policy, loaded in headless Chromium (software WebGL). The page runs without an
// error or warning, the picture changes between t = 0 and later, and the robot's red links are
// in both pictures, in another place in the second (the fixed camera; the robot walks).
// Also the command-line errors: three.js not installed, a missing checkpoint, another robot's
// or a truncated recording.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <nlohmann/json.hpp>

#include "common/files.hpp"
#include "scratch_dir.hpp"
#include "tests/tools/run_ogmp.hpp"
#include "viewer/headless_browser.hpp"
#include "viewer/png_image.hpp"

using namespace ogmp;
using Catch::Matchers::Contains;

namespace {

const std::string kCheckpoint = test::bh_soccer_kick_run() + "/checkpoints/latest.ckpt";

// The robot's link colour (viewer/page/replay.html, ROBOT), drawn unlit with flat=1.
struct RedPixels {
  int count = 0;
  double x = 0, y = 0;  // centroid
};

// lit = false: the flat colour within 6 levels; lit = true (shaded, or through a video codec):
// any strongly red pixel (nothing else in the scene is red).
RedPixels red_pixels(const viewer::RgbImage& img, bool lit = false) {
  RedPixels r;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const uint8_t* p = img.at(x, y);
      const bool red = lit ? (p[0] > 90 && p[0] > 2 * p[1] && p[0] > 2 * p[2])
                           : (std::abs(p[0] - 0xd0) <= 6 && std::abs(p[1] - 0x30) <= 6 &&
                              std::abs(p[2] - 0x30) <= 6);
      if (red) {
        ++r.count;
        r.x += x;
        r.y += y;
      }
    }
  if (r.count) r.x /= r.count, r.y /= r.count;
  return r;
}

}  // namespace

TEST_CASE("the replay page runs in headless Chromium and shows the robot moving", "[browser]") {
  test::ScratchDir dir;
  const auto page = dir / "kick.html", rec = dir / "kick.json";
  const test::Result r = test::run_ogmp("play --checkpoint " + kCheckpoint + " --record " +
                                        rec.string() + " --html " + page.string());
  INFO(r.output);
  REQUIRE(r.status == 0);
  REQUIRE(std::filesystem::file_size(page) > 1'000'000);  // three.js is inlined

  // No error or warning while it loads and draws (the page logs them into #console-errors),
  // and it finished drawing.
  const auto first = dir / "t0.png", later = dir / "t3.png";
  for (const auto& [hash, png] : {std::pair{"t=0&camera=fixed&flat=1&ui=0", first},
                                  {"t=3&camera=fixed&flat=1&ui=0", later}}) {
    const std::string dom = viewer::screenshot(page, hash, 320, 240, png);
    INFO(hash << "\n" << dom.substr(0, 300));
    CHECK_THAT(dom, Contains("data-ready=\"1\""));
    CHECK_THAT(dom, Contains("<pre id=\"console-errors\" class=\"hidden\"></pre>"));
    CHECK(viewer::replay_page_problems(dom).empty());
  }
  const viewer::RgbImage a = viewer::read_png(first), b = viewer::read_png(later);
  REQUIRE(a.width == 320);
  REQUIRE(a.height == 240);
  CHECK(a.rgb != b.rgb);
  const RedPixels ra = red_pixels(a), rb = red_pixels(b);
  INFO("red pixels " << ra.count << " at (" << ra.x << ", " << ra.y << "), then " << rb.count
                     << " at (" << rb.x << ", " << rb.y << ")");
  CHECK(ra.count >= 20);
  CHECK(rb.count >= 20);
  CHECK(std::hypot(ra.x - rb.x, ra.y - rb.y) > 5.0);
}

TEST_CASE("play and view report bad input for the replay",
          "[viewer][cli][bad_input][integration]") {
  test::ScratchDir dir;
  // A missing checkpoint, before anything else.
  test::check_fails_with(
      "play --checkpoint " + (dir / "none.ckpt").string() + " --html " + (dir / "a.html").string(),
      {"none.ckpt", "does not exist"});
  // three.js not installed: how to install it.
  setenv("OGMP_THREE_DIR", (dir / "no-three").c_str(), 1);
  test::check_fails_with(
      "play --checkpoint " + kCheckpoint + " --html " + (dir / "a.html").string(),
      {"three.js is not installed", "npm install"});
  unsetenv("OGMP_THREE_DIR");
  CHECK_FALSE(std::filesystem::exists(dir / "a.html"));
  test::check_fails_with("play --checkpoint " + kCheckpoint + " --keyframes 3",
                         {"--keyframes N needs --png"});

  // A recording of another robot than the one named, and a truncated one.
  const auto rec = dir / "kick.json";
  const test::Result r =
      test::run_ogmp("play --checkpoint " + kCheckpoint + " --record " + rec.string());
  INFO(r.output);
  REQUIRE(r.status == 0);
  test::check_fails_with(
      "view " + rec.string() + " --robot unitree_h1 --out " + (dir / "b.html").string(),
      {"kick.json", "robot 'berkeley_humanoid', not 'unitree_h1'"});
  const std::string text = read_file(rec);
  write_file_atomic(rec, text.substr(0, text.size() - 1000));
  test::check_fails_with("view " + rec.string() + " --out " + (dir / "b.html").string(),
                         {"kick.json", "truncated"});
  test::check_fails_with(
      "view " + (dir / "none.json").string() + " --out " + (dir / "b.html").string(),
      {"none.json", "does not exist"});
}

namespace {

// Runs a shell command, returning its standard output (empty when it failed).
std::string shell_output(const std::string& command) {
  std::string out;
  if (FILE* p = popen(command.c_str(), "r")) {
    char buf[256];
    while (fgets(buf, sizeof buf, p)) out += buf;
    if (pclose(p) != 0) out.clear();
  }
  return out;
}

}  // namespace

TEST_CASE("view --video encodes one frame per 1/fps of the replay, and the frames move",
          "[browser]") {
  if (shell_output("command -v ffmpeg").empty() || shell_output("command -v ffprobe").empty())
    FAIL("ffmpeg and ffprobe are needed (apt-get install ffmpeg; tools/bootstrap.sh does)");
  test::ScratchDir dir;
  const auto rec = dir / "kick.json", cut = dir / "cut.json", mp4 = dir / "kick.mp4";
  const test::Result r =
      test::run_ogmp("play --checkpoint " + kCheckpoint + " --record " + rec.string());
  INFO(r.output);
  REQUIRE(r.status == 0);
  // The first 1.5 s of the episode: at 2 frames per second, frames at t = 0, 0.5, 1 and 1.5
  // (each frame is one headless-browser screenshot, so the test keeps them few).
  nlohmann::json replay = nlohmann::json::parse(read_file(rec));
  nlohmann::json frames = nlohmann::json::array();
  for (const auto& f : replay["frames"])
    if (f["t"].get<double>() <= 1.51) frames.push_back(f);  // t is a float sum of 1/30 s steps
  REQUIRE(frames.back()["t"].get<double>() == Approx(1.5).margin(1e-4));
  replay["frames"] = frames;
  write_file_atomic(cut, replay.dump());

  const test::Result v = test::run_ogmp("view " + cut.string() + " --video " + mp4.string() +
                                        " --video-fps 2 --size 200");
  INFO(v.output);
  REQUIRE(v.status == 0);
  REQUIRE(std::filesystem::exists(mp4));
  // ffprobe counts the decoded frames; width 200, height 5/6 of it rounded to even by the
  // encoder's scale filter.
  const std::string probe = shell_output(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=codec_name,width,height,nb_read_frames -of csv=p=0 '" +
      mp4.string() + "'");
  INFO("ffprobe: " << probe);
  CHECK(probe.rfind("h264,200,166,4", 0) == 0);

  // First and last frame decoded back to PNG: the picture changed, and the robot's red links
  // are in both, in other places (the fixed camera; the robot walks towards the ball).
  REQUIRE(std::system(("ffmpeg -v error -i '" + mp4.string() + "' '" +
                       (dir / "frame_%d.png").string() + "'")
                          .c_str()) == 0);
  const viewer::RgbImage a = viewer::read_png(dir / "frame_1.png"),
                         b = viewer::read_png(dir / "frame_4.png");
  CHECK(a.rgb != b.rgb);
  const RedPixels ra = red_pixels(a, true), rb = red_pixels(b, true);
  INFO("red pixels " << ra.count << " at (" << ra.x << ", " << ra.y << "), then " << rb.count
                     << " at (" << rb.x << ", " << rb.y << ")");
  CHECK(ra.count >= 10);
  CHECK(rb.count >= 10);
  CHECK(std::hypot(ra.x - rb.x, ra.y - rb.y) > 2.0);
}
