#include "viewer/replay_file.hpp"

#include "common/error.hpp"
#include "common/files.hpp"
#include "viewer/replay_recording.hpp"

namespace ogmp::viewer {

using nlohmann::json;

json load_replay(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path))
    throw Error("recording '" + path.string() + "' does not exist");
  const std::string text = read_file(path);
  json replay;
  try {
    replay = json::parse(text);
  } catch (const json::parse_error& e) {
    const bool at_end = e.byte >= text.size();
    throw Error("recording '" + path.string() + "' is " +
                (at_end ? "truncated" : "not valid JSON") + " (byte " + std::to_string(e.byte) +
                " of " + std::to_string(text.size()) + "): " + e.what());
  }
  check_replay(replay, path.string());
  return replay;
}

void check_replay(const json& replay, const std::string& source) {
  auto fail = [&](const std::string& what) { throw Error("recording '" + source + "': " + what); };
  if (!replay.is_object() || replay.value("format", "") != kReplayFormat) {
    fail("not an ogmp replay (no \"format\": \"" + std::string(kReplayFormat) +
         "\"; record one with `ogmp play --checkpoint FILE --record FILE.json` on a "
         "loco-manipulation task)");
  }
  if (replay.value("format_version", 0) != kReplayFormatVersion) {
    fail("format_version " + replay.value("format_version", json(0)).dump() + ", this ogmp reads " +
         std::to_string(kReplayFormatVersion));
  }
  const json& geometry = replay.value("geometry", json());
  if (!geometry.is_object() || !geometry.contains("robot") ||
      !geometry["robot"].contains("bodies") || !geometry.contains("terrain")) {
    fail("no \"geometry\" with \"robot\".bodies and \"terrain\"");
  }
  const size_t bodies = geometry["robot"]["bodies"].size();
  if (!replay.contains("frames") || !replay["frames"].is_array() || replay["frames"].empty())
    fail("no frames");
  if (!replay.contains("initial") || !replay["initial"].contains("links"))
    fail("no \"initial\" frame with link poses");
  json frames = replay["frames"];
  frames.insert(frames.begin(), replay["initial"]);
  for (size_t k = 0; k < frames.size(); ++k) {
    const json& f = frames[k];
    if (!f.is_object() || !f.contains("t") || !f.contains("mode"))
      fail("frame " + std::to_string(k) + " has no t or mode");
    if (!f.contains("links")) continue;  // a final frame may carry none (docs/replay-format.md)
    if (!f["links"].is_array() || f["links"].size() != bodies) {
      fail("frame " + std::to_string(k) + " has " + std::to_string(f["links"].size()) +
           " link poses, the robot '" + geometry["robot"].value("name", "?") + "' has " +
           std::to_string(bodies) + " bodies");
    }
    for (const json& pose : f["links"]) {
      if (!pose.is_array() || pose.size() != 7)
        fail("frame " + std::to_string(k) + " has a link pose that is not 7 numbers");
    }
  }
}

void check_replay_robot(const json& replay, const std::string& robot, const std::string& source) {
  if (robot.empty()) return;
  const std::string recorded = replay.value("robot", "");
  if (recorded != robot) {
    throw Error("recording '" + source + "' is of robot '" + recorded + "', not '" + robot + "'");
  }
}

}  // namespace ogmp::viewer
