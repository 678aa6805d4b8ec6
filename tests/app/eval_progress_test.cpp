// The evaluation's progress lines: one at each quarter of the step limit, naming the episodes
// still running; none for a short evaluation.
#include "app/eval_progress.hpp"

#include <catch2/catch.hpp>
#include <cstdio>
#include <string>

using ogmp::app::EvalProgress;

namespace {

// Steps `steps` times with `running(step)` episodes of `episodes` unfinished; the printed text.
template <typename Running>
std::string progress_text(int episodes, int max_steps, int steps, Running running) {
  std::FILE* out = std::tmpfile();
  REQUIRE(out != nullptr);
  EvalProgress progress(episodes, max_steps, out);
  for (int s = 1; s <= steps; ++s) {
    ogmp::rl::Mask mask = ogmp::rl::Mask::Zero(episodes);
    mask.head(running(s)).setOnes();
    progress.observe(mask);
  }
  std::rewind(out);
  std::string text;
  for (int c = std::fgetc(out); c != EOF; c = std::fgetc(out)) text += char(c);
  std::fclose(out);
  return text;
}

}  // namespace

TEST_CASE("a long evaluation reports each quarter of its steps", "[eval]") {
  // 1000 episodes of 450 steps; after step s, 1000 - 2 s are still running.
  const std::string text = progress_text(1000, 450, 450, [](int s) { return 1000 - 2 * s; });
  CHECK(text ==
        "eval: step 112 of 450, 776 of 1000 episodes still running\n"
        "eval: step 225 of 450, 550 of 1000 episodes still running\n"
        "eval: step 337 of 450, 326 of 1000 episodes still running\n");
}

TEST_CASE("an evaluation that ends early stops reporting with it", "[eval]") {
  const std::string text = progress_text(1000, 450, 200, [](int) { return 10; });
  CHECK(text == "eval: step 112 of 450, 10 of 1000 episodes still running\n");
}

TEST_CASE("a short evaluation prints no progress", "[eval]") {
  // 100 x 450 = 45 000 env steps, below EvalProgress::kMinEnvSteps.
  CHECK(progress_text(100, 450, 450, [](int) { return 100; }).empty());
  CHECK(progress_text(20000, 3, 3, [](int) { return 1; }).empty());       // too few steps to split
  CHECK(progress_text(112, 450, 450, [](int) { return 1; }).size() > 0);  // 50 400 steps
}
