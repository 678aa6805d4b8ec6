// A run's learning curves, drawn from its metrics.csv.
#include "report/learning_curves.hpp"

#include <catch2/catch.hpp>
#include <filesystem>

#include "common/files.hpp"
#include "tests/support/temp_dir.hpp"

using namespace ogmp;
using Catch::Matchers::Contains;

TEST_CASE("learning curves are drawn from a run's metrics.csv", "[report][learning_curves]") {
  const auto run = test::scratch("run");
  std::filesystem::create_directories(run);
  write_file_atomic(run / "metrics.csv",
                    "iteration,mean_return,mean_length,episode/success,reward/"
                    "goal\n1,0.5,10,0.25,1\n2,1.5,12,0.75,2\n");
  report::write_learning_curves(run);
  const std::string svg = read_file(run / "learning_curves.svg");
  CHECK_THAT(svg, Contains("Training: run") && Contains("mean return") && Contains("success") &&
                      Contains("goal"));
}
