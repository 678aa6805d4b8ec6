// Reading recordings back: a good one loads; a truncated one, another program's JSON, one with
// a frame of the wrong size, another robot's, and a missing file are refused with the file named.
#include "viewer/replay_file.hpp"

#include <catch2/catch.hpp>

#include "common/error.hpp"
#include "common/files.hpp"
#include "scratch_dir.hpp"

using namespace ogmp;
using Catch::Matchers::Contains;
using nlohmann::json;

namespace {

// A minimal recording of a two-body robot, two frames.
json tiny_replay() {
  const json pose = {0, 0, 0.5, 1, 0, 0, 0};
  return {
      {"format", "ogmp-replay"},
      {"format_version", 1},
      {"task", "soccer-kick"},
      {"robot", "berkeley_humanoid"},
      {"geometry",
       {{"robot",
         {{"name", "berkeley_humanoid"},
          {"bodies", json::array({json::object(), json::object()})}}},
        {"object", nullptr},
        {"terrain", {{"type", "plane"}, {"pieces", json::array()}}}}},
      {"initial", {{"t", 0.0}, {"mode", 0}, {"links", {pose, pose}}}},
      {"frames", {{{"t", 0.1}, {"mode", 0}, {"links", {pose, pose}}}, {{"t", 0.2}, {"mode", 1}}}}};
}

}  // namespace

TEST_CASE("a recording is read back and checked", "[viewer][replay_file][bad_input]") {
  test::ScratchDir dir;
  const auto file = dir / "episode.json";
  const std::string text = tiny_replay().dump();
  write_file_atomic(file, text);
  const json replay = viewer::load_replay(file);
  CHECK(replay["frames"].size() == 2);
  CHECK_NOTHROW(viewer::check_replay_robot(replay, "berkeley_humanoid", file.string()));
  CHECK_NOTHROW(viewer::check_replay_robot(replay, "", file.string()));

  SECTION("another robot than the one named") {
    CHECK_THROWS_WITH(
        viewer::check_replay_robot(replay, "unitree_g1", file.string()),
        Contains("episode.json") && Contains("robot 'berkeley_humanoid', not 'unitree_g1'"));
  }
  SECTION("truncated") {
    write_file_atomic(file, text.substr(0, text.size() / 2));
    CHECK_THROWS_WITH(viewer::load_replay(file), Contains("episode.json") && Contains("truncated"));
  }
  SECTION("not a replay") {
    write_file_atomic(file, R"({"task": "reach-avoid", "frames": []})");
    CHECK_THROWS_WITH(viewer::load_replay(file),
                      Contains("not an ogmp replay") && Contains("ogmp play"));
  }
  SECTION("a frame with the wrong number of link poses") {
    json bad = tiny_replay();
    bad["frames"][0]["links"].erase(1);
    write_file_atomic(file, bad.dump());
    CHECK_THROWS_WITH(viewer::load_replay(file),
                      Contains("frame 1 has 1 link poses") && Contains("has 2 bodies"));
  }
  SECTION("missing") {
    CHECK_THROWS_WITH(viewer::load_replay(dir / "none.json"),
                      Contains("none.json") && Contains("does not exist"));
  }
}
