// The rules for starting a run: a new run, a resume and an init-from, each refusing what it
// cannot honour with a message naming the flag; nothing is written before create_run_directory.
#include "app/run_directory.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <functional>
#include <regex>
#include <vector>

#include "common/error.hpp"
#include "tests/support/temp_dir.hpp"

using namespace ogmp;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

app::RunRequest reach_avoid(const fs::path& out) {
  app::RunRequest r;
  r.task = "reach-avoid";
  r.out = out.string();
  return r;
}

// A run directory as a new run leaves it before training: config.toml and checkpoints/.
fs::path made_run(const std::string& name, const std::vector<std::string>& sets = {}) {
  const fs::path dir = test::scratch(name);
  app::RunRequest r = reach_avoid(dir);
  r.sets = sets;
  const app::RunSetup s = app::plan_run(r);
  app::create_run_directory(s.dir, s.config);  // the lock goes with the returned object
  return dir;
}

}  // namespace

TEST_CASE("a new run resolves defaults, --set and the shortcut flags, later sources winning",
          "[app][run_directory]") {
  const fs::path out = test::scratch("new_run");
  app::RunRequest r = reach_avoid(out);
  r.sets = {"train.seed=5", "env.num_envs=50"};
  r.envs = "64";  // shortcuts apply after --set
  r.iterations = "7";
  const app::RunSetup s = app::plan_run(r);
  CHECK(s.start == app::RunStart::kNew);
  CHECK(s.dir == out);
  CHECK(s.config.string("task") == "reach-avoid");
  CHECK(s.config.integer("train.seed") == 5);
  CHECK(s.config.integer("env.num_envs") == 64);
  CHECK(s.config.integer("train.iterations") == 7);
  CHECK_FALSE(fs::exists(out));  // planning writes nothing
}

TEST_CASE("without --out a run goes to runs/<task>/<UTC time>", "[app][run_directory]") {
  app::RunRequest r;
  r.task = "reach-avoid";
  const app::RunSetup s = app::plan_run(r);
  CHECK(std::regex_match(s.dir.string(), std::regex(R"(runs/reach-avoid/\d{8}-\d{6})")));
}

TEST_CASE("a run directory is created once: config.toml, checkpoints/, then refused",
          "[app][run_directory]") {
  const fs::path dir = made_run("created");
  CHECK(fs::is_directory(dir / "checkpoints"));
  REQUIRE(fs::exists(dir / "config.toml"));
  const Config stored = Config::from_file(dir / "config.toml");
  CHECK(stored.string("task") == "reach-avoid");
  const app::RunSetup again = app::plan_run(reach_avoid(dir));
  CHECK_THROWS_WITH(app::create_run_directory(again.dir, again.config),
                    Contains("already holds a run") && Contains("--resume " + dir.string()));
}

TEST_CASE("a new run refuses train.init_from set by hand", "[app][run_directory][bad_input]") {
  app::RunRequest r = reach_avoid(test::scratch("init_by_hand"));
  r.sets = {"train.init_from=\"elsewhere\""};
  CHECK_THROWS_WITH(app::plan_run(r),
                    Contains("recorded by --init-from") && Contains("--init-from elsewhere"));
}

TEST_CASE("a resume keeps the stored config and changes only --iterations and --threads",
          "[app][run_directory]") {
  const fs::path dir = made_run("resumed", {"train.seed=8"});
  app::RunRequest r;
  r.task = "reach-avoid";
  r.resume = dir.string();
  r.iterations = "9";
  r.threads = "1";
  const app::RunSetup s = app::plan_run(r);
  CHECK(s.start == app::RunStart::kResume);
  CHECK(s.dir == dir);
  CHECK(s.config.integer("train.seed") == 8);
  CHECK(s.config.integer("train.iterations") == 9);
  CHECK(s.config.integer("train.threads") == 1);

  SECTION("any other change is refused") {
    for (auto change : std::vector<std::function<void(app::RunRequest&)>>{
             [](app::RunRequest& q) { q.sets = {"ppo.gamma=0.9"}; },
             [](app::RunRequest& q) { q.envs = "8"; }, [](app::RunRequest& q) { q.seed = "1"; },
             [](app::RunRequest& q) { q.robot = "hector_v1"; },
             [](app::RunRequest& q) { q.task_given = true; },
             [](app::RunRequest& q) { q.config_file = "x.toml"; }}) {
      app::RunRequest q = r;
      change(q);
      CHECK_THROWS_WITH(app::plan_run(q),
                        Contains("--resume continues a run exactly as configured"));
    }
  }
  SECTION("a directory without config.toml is not a run") {
    r.resume = test::scratch("not_a_run").string();
    CHECK_THROWS_WITH(app::plan_run(r), Contains("is not a run directory"));
  }
  SECTION("--resume and --init-from together are refused") {
    r.init_from = dir.string();
    CHECK_THROWS_WITH(app::plan_run(r), Contains("pass only one"));
  }
}

TEST_CASE("an init-from starts a new run from the source's config with the changes named",
          "[app][run_directory]") {
  const fs::path source = made_run("source", {"train.seed=4"});
  const fs::path out = test::scratch("fine_tuned");
  app::RunRequest r;
  r.task = "reach-avoid";
  r.init_from = source.string();
  r.out = out.string();
  r.sets = {"reward.preference_weight=0"};
  r.iterations = "6";
  const app::RunSetup s = app::plan_run(r);
  CHECK(s.start == app::RunStart::kInitFrom);
  CHECK(s.dir == out);
  CHECK(s.source == source);
  CHECK(s.config.integer("train.seed") == 4);
  CHECK(s.config.real("reward.preference_weight") == 0.0);
  CHECK(s.config.integer("train.iterations") == 6);
  CHECK(s.config.string("train.init_from") == source.string());

  SECTION("what decides the checkpoint's shapes and streams stays the source's") {
    app::RunRequest q = r;
    q.sets = {"env.num_envs=10"};
    CHECK_THROWS_WITH(app::plan_run(q), Contains("'env.num_envs' must stay the source run's"));
    q.sets = {"train.seed=5"};
    CHECK_THROWS_WITH(app::plan_run(q), Contains("'train.seed' must stay the source run's"));
    for (auto change : std::vector<std::function<void(app::RunRequest&)>>{
             [](app::RunRequest& p) { p.envs = "8"; }, [](app::RunRequest& p) { p.seed = "1"; },
             [](app::RunRequest& p) { p.task_given = true; }}) {
      app::RunRequest p = r;
      change(p);
      CHECK_THROWS_WITH(
          app::plan_run(p),
          Contains("--init-from keeps the source run's task, robot, env count and seed"));
    }
  }
}
