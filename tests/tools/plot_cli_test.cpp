// `ogmp plot RUN... --out FILE.svg`: several runs' learning curves on shared axes; a missing run,
// a malformed metrics.csv or an unknown metric is named.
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

namespace {

size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

}  // namespace

TEST_CASE("ogmp plot draws one line per run in each metric's panel", "[cli][plot]") {
  const fs::path a = fake_run("plot_run_a",
                              "iteration,env_steps,mean_return,mean_length,episode/success\n"
                              "1,100,1.5,10,0\n2,200,2.5,12,0.1\n3,300,3.0,15,0.2\n");
  const fs::path b = fake_run("plot_run_b",
                              "iteration,env_steps,mean_return,mean_length,episode/success\n"
                              "1,100,0.5,8,0\n2,200,1.0,9,0\n");
  const fs::path out = scratch("plot.svg");
  Result r = run_ogmp("plot " + a.string() + " " + b.string() + " --out " + out.string());
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.output, Contains("2 runs, 3 panels against env_steps"));
  const std::string svg = ogmp::read_file(out);
  CHECK(count(svg, "<polyline") == 6);  // 3 panels (return, length, episode/success) x 2 runs
  // The runs are named once, above the panels, where no name covers a line.
  CHECK(count(svg, "plot_run_a") == 1);
  CHECK(count(svg, "plot_run_b") == 1);
  CHECK_THAT(svg, Contains("episode/success") && Contains("env_steps"));

  r = run_ogmp("plot " + a.string() + " " + b.string() + " --out " + out.string() +
               " --x iteration --metrics mean_return");
  REQUIRE(r.status == 0);
  CHECK(count(ogmp::read_file(out), "<polyline") == 2);

  fs::remove_all(a);
  fs::remove_all(b);
  fs::remove(out);
}

TEST_CASE("ogmp plot names a bad run, row or metric", "[cli][plot][bad_input]") {
  const fs::path out = scratch("plot_bad.svg");
  check_fails_with("plot /nonexistent/run --out " + out.string(),
                   {"'/nonexistent/run' is not a run directory"});

  const fs::path bad =
      fake_run("plot_run_bad", "iteration,env_steps,mean_return\n1,100,1.0\n2,200,oops\n");
  check_fails_with("plot " + bad.string() + " --out " + out.string(),
                   {"metrics.csv':3", "'oops' in column 'mean_return' is not a number"});

  const fs::path short_row = fake_run("plot_run_short", "iteration,env_steps,mean_return\n1,100\n");
  check_fails_with("plot " + short_row.string() + " --out " + out.string(),
                   {"metrics.csv':2: 2 values, the header has 3 columns"});

  const fs::path ok = fake_run("plot_run_ok", "iteration,env_steps,mean_return\n1,100,1.0\n");
  check_fails_with("plot " + ok.string() + " --out " + out.string() + " --metrics episode/fall",
                   {"no run has the metric 'episode/fall'", "mean_return"});
  check_fails_with("plot " + ok.string() + " --out " + out.string() + " --x seconds",
                   {"no column 'seconds' for --x"});
  CHECK_FALSE(fs::exists(out));
  for (const auto& d : {bad, short_row, ok}) fs::remove_all(d);
}

TEST_CASE("ogmp plot --transitions puts the runs' transition matrices side by side",
          "[cli][plot]") {
  const fs::path a = scratch("plot_transitions_a"), b = scratch("plot_transitions_b");
  fs::create_directories(a);
  fs::create_directories(b);
  std::ofstream(a / "eval.json")
      << R"({"modes": ["reach", "avoid"], "transition_matrix": [[0.9, 0.05], [0.0, 0.05]]})";
  std::ofstream(b / "eval.json")
      << R"({"modes": ["reach", "avoid"], "transition_matrix": [[0.7, 0.125], [0.0625, 0.1125]]})";
  const fs::path out = scratch("transitions.svg");
  Result r =
      run_ogmp("plot " + a.string() + " " + b.string() + " --transitions --out " + out.string());
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.output, Contains("the transition matrices of 2 runs"));
  const std::string svg = ogmp::read_file(out);
  CHECK(count(svg, "<rect x=") == 8);  // 2 runs x 2 x 2 cells (the background has no x)
  CHECK_THAT(svg, Contains(">0.9000<") && Contains(">0.1250<") && Contains(">0.0625<"));
  CHECK_THAT(svg, Contains("plot_transitions_a") && Contains("plot_transitions_b"));
  // One colour scale: the largest value of both runs is the darkest cell, the other run's 0.7
  // is lighter.
  CHECK(count(svg, "fill='rgb(55,55,255)'") == 1);

  // The file itself may be named; bad files are named with what is wrong.
  r = run_ogmp("plot " + (a / "eval.json").string() + " --transitions --out " + out.string());
  CHECK(r.status == 0);
  std::ofstream(b / "eval.json")
      << R"({"modes": ["reach", "avoid"], "transition_matrix": [[0.7, 0.1]]})";
  check_fails_with("plot " + b.string() + " --transitions --out " + out.string(),
                   {"plot_transitions_b/eval.json", "one row per mode"});
  std::ofstream(b / "eval.json")
      << R"({"modes": ["reach", "avoid"], "transition_matrix": [[0.7, 1.5], [0, 0]]})";
  check_fails_with("plot " + b.string() + " --transitions --out " + out.string(),
                   {"not a probability"});
  std::ofstream(b / "eval.json") << "{\"modes\": [";
  check_fails_with("plot " + b.string() + " --transitions --out " + out.string(),
                   {"is not valid JSON"});
  fs::remove(b / "eval.json");
  check_fails_with("plot " + b.string() + " --transitions --out " + out.string(),
                   {"does not exist", "ogmp eval --run"});

  fs::remove_all(a);
  fs::remove_all(b);
  fs::remove(out);
}
