// Runs at equal budgets: each run's row nearest the budget, averaged over the window before it.
#include "report/run_comparison.hpp"

#include <catch2/catch.hpp>

#include "common/error.hpp"
#include "common/files.hpp"
#include "tests/support/temp_dir.hpp"

using namespace ogmp;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

std::string fake_run(const std::string& name, const std::string& csv) {
  const fs::path dir = test::scratch(name);
  fs::create_directories(dir);
  write_file_atomic(dir / "metrics.csv", csv);
  return dir.string();
}

}  // namespace

TEST_CASE("compare_runs averages the window up to each budget's nearest row", "[report][compare]") {
  const std::string a =
      fake_run("a", "iteration,env_steps,mean_return\n1,100,1\n2,200,2\n3,300,4\n");
  const std::string b =
      fake_run("b", "iteration,env_steps,mean_return,episode/fall\n1,150,10,0\n2,300,20,1\n");
  // Budget 300, window 2: a averages its rows 2 and 3 (return 3; no fall column: "-"), b its
  // rows 1 and 2 (return 15, fall 0.5). Budget 1000 is beyond both runs' last row + 50.
  const report::Comparison c =
      report::compare_runs({{a, b}, {300, 1000}, "env_steps", 2, {"mean_return", "episode/fall"}});
  CHECK_THAT(c.markdown,
             Contains("| env_steps | run | row's env_steps | rows | mean_return | episode/fall |"));
  CHECK_THAT(c.markdown, Contains("| 300 | " + a + " | 300 | 2 | 3 | - |"));
  CHECK_THAT(c.markdown, Contains("| 300 | " + b + " | 300 | 2 | 15 | 0.5 |"));
  CHECK_THAT(c.markdown, Contains("| 1000 | " + a + " | not reached |"));
  CHECK_THAT(c.markdown, Contains("| 1000 | " + b + " | not reached |"));
  CHECK_THAT(c.csv, Contains("300," + a + ",300,2,3,\n"));
}

TEST_CASE("compare_runs names what it cannot compare", "[report][compare][bad_input]") {
  const std::string a = fake_run("a", "iteration,env_steps,mean_return\n1,100,1\n");
  CHECK_THROWS_WITH(report::compare_runs({{}, {}, "env_steps", 2, {}}),
                    Contains("name at least one run"));
  CHECK_THROWS_WITH(report::compare_runs({{a}, {}, "env_steps", 0, {}}),
                    Contains("--window must be at least 1"));
  CHECK_THROWS_WITH(report::compare_runs({{a}, {}, "env_steps", 1, {"nope"}}),
                    Contains("no run has the metric 'nope'"));
}
