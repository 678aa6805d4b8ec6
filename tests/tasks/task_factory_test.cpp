#include "tasks/task_factory.hpp"

#include <catch2/catch.hpp>

#include "common/error.hpp"

using Catch::Matchers::Contains;

TEST_CASE("unknown tasks are named with the known ones", "[tasks]") {
  CHECK_THROWS_WITH(ogmp::tasks::task_defaults_path("soccer-dribble"),
                    Contains("unknown task 'soccer-dribble'") && Contains("reach-avoid"));
}

TEST_CASE("task files on a shared base resolve to every key of the task", "[tasks][config]") {
  // soccer-kick.toml holds only what differs from loco_manipulation.toml.
  const ogmp::Config kick = ogmp::tasks::load_task_config("soccer-kick");
  CHECK(kick.string("task") == "soccer-kick");
  CHECK(kick.string("oracle.variant") == "kick");
  CHECK(kick.real("reward.base_position") == 0.3);  // from the base
  CHECK(kick.string("robots.unitree_h1.object") == "soccer_ball");
  // soccer-stop's ball rolls to rest; the other keys of the robot's section stay the base's.
  const ogmp::Config stop = ogmp::tasks::load_task_config("soccer-stop");
  for (const char* robot : {"hector_v1", "berkeley_humanoid", "unitree_g1", "unitree_h1"}) {
    CAPTURE(robot);
    CHECK(stop.string(std::string("robots.") + robot + ".object") == "soccer_ball_rolling");
    CHECK(stop.real(std::string("robots.") + robot + ".object_height") == 0.07);
  }
  const ogmp::Config slope = ogmp::tasks::load_task_config("move-box-slope");  // on move-box.toml
  CHECK(slope.string("env.terrain") == "slope");
  CHECK(slope.string("oracle.variant") == "box");
  CHECK(slope.string("robots.unitree_h1.object") == "box_1p5m");
  CHECK(slope.reals("env.heading_range_deg") == std::vector<double>{0.0, 0.0});
  CHECK_FALSE(slope.has("base"));
  // The base is not a task of its own.
  CHECK_THROWS_WITH(ogmp::tasks::task_defaults_path("loco_manipulation"), Contains("unknown task"));
}
