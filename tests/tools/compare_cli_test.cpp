// `ogmp compare RUN... --at ...`: runs side by side at equal budgets, each the mean of the last
// --window rows up to the row nearest the budget; numbers worked out by hand.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>

#include "common/files.hpp"
#include "run_ogmp.hpp"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using ogmp::test::check_fails_with;
using ogmp::test::fake_run;
using ogmp::test::Result;
using ogmp::test::run_ogmp;
using ogmp::test::scratch;

TEST_CASE("ogmp compare averages each run's rows up to the budget's nearest row",
          "[cli][compare]") {
  // Run a: 100 env steps per iteration; run b: 150, and it has no episode/fall column.
  const fs::path a = fake_run("compare_a",
                              "iteration,env_steps,mean_return,mean_length,episode/fall\n"
                              "1,100,1,10,0.5\n2,200,2,20,0.25\n3,300,4,30,0\n4,400,8,40,0\n");
  const fs::path b = fake_run("compare_b",
                              "iteration,env_steps,mean_return,mean_length\n"
                              "1,150,10,5\n2,300,20,6\n");
  const fs::path csv = scratch("compare.csv");
  const Result r = run_ogmp("compare " + a.string() + " " + b.string() +
                            " --at 290,400 --window 2 --csv " + csv.string());
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.output, Contains("| env_steps | run | row's env_steps | rows | mean_return | "
                                "mean_length | episode/fall |"));
  // At 290: a's nearest row is 300 (mean of rows 200 and 300), b's is 300 (rows 150 and 300).
  CHECK_THAT(r.output, Contains("| 290 | " + a.string() + " | 300 | 2 | 3 | 25 | 0.125 |"));
  CHECK_THAT(r.output, Contains("| 290 | " + b.string() + " | 300 | 2 | 15 | 5.5 | - |"));
  // At 400: a's last row; b ended at 300, more than half a step before 400.
  CHECK_THAT(r.output, Contains("| 400 | " + a.string() + " | 400 | 2 | 6 | 35 | 0 |"));
  CHECK_THAT(r.output, Contains("| 400 | " + b.string() + " | not reached |"));
  const std::string rows = ogmp::read_file(csv);
  CHECK_THAT(rows,
             Contains("env_steps,run,row_env_steps,rows,mean_return,mean_length,episode/fall\n"));
  CHECK_THAT(rows, Contains("290," + b.string() + ",300,2,15,5.5,\n"));
  CHECK_THAT(rows, Contains("400," + b.string() + ",,0,,,\n"));

  // Without --at: the last budget both reached (300); a window longer than the run averages
  // what there is; iterations as the x axis.
  const Result last =
      run_ogmp("compare " + a.string() + " " + b.string() + " --metrics mean_return --window 10");
  REQUIRE(last.status == 0);
  CHECK_THAT(last.output, Contains("| 300 | " + a.string() + " | 300 | 3 | 2.333 |"));
  CHECK_THAT(last.output, Contains("| 300 | " + b.string() + " | 300 | 2 | 15 |"));
  const Result by_iteration =
      run_ogmp("compare " + a.string() + " --x iteration --at 1 --window 1 --metrics episode/fall");
  REQUIRE(by_iteration.status == 0);
  CHECK_THAT(by_iteration.output, Contains("| 1 | " + a.string() + " | 1 | 1 | 0.5 |"));

  // A rounded budget within 1 % of a run's end still counts as reached.
  const fs::path c = fake_run("compare_c", "iteration,env_steps,mean_return\n1,1000,1\n2,1001,3\n");
  const Result rounded = run_ogmp("compare " + c.string() + " --at 1010,1020 --window 1");
  REQUIRE(rounded.status == 0);
  CHECK_THAT(rounded.output, Contains("| 1010 | " + c.string() + " | 1001 | 1 | 3 |"));
  CHECK_THAT(rounded.output, Contains("| 1020 | " + c.string() + " | not reached |"));

  check_fails_with("compare " + a.string() + " --metrics episode/success",
                   {"no run has the metric 'episode/success'"});
  check_fails_with("compare " + a.string() + " --x seconds", {"no column 'seconds' for --x"});
  check_fails_with("compare " + a.string() + " --window 0", {"--window must be at least 1"});
  check_fails_with("compare /nonexistent/run", {"'/nonexistent/run' is not a run directory"});
  for (const auto& p : {a, b, c, csv}) fs::remove_all(p);
}
