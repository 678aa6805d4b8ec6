#include "tasks/task_factory.hpp"

#include <catch2/catch.hpp>

#include "common/error.hpp"

using Catch::Matchers::Contains;

TEST_CASE("unknown tasks are named with the known ones", "[tasks]") {
  CHECK_THROWS_WITH(ogmp::tasks::task_defaults_path("soccer-dribble"),
                    Contains("unknown task 'soccer-dribble'") && Contains("reach-avoid"));
}
