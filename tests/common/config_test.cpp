#include "common/config.hpp"

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "common/error.hpp"

using Catch::Matchers::Contains;
using ogmp::Config;

namespace {
Config defaults() {
  return Config::from_string(R"(
task = "reach-avoid"
[env]
num_envs = 64
dt = 0.1
hidden = [64, 64]
evaluate = false
)",
                             "defaults.toml");
}
}  // namespace

TEST_CASE("config reads typed values with origins", "[config]") {
  Config c = defaults();
  CHECK(c.integer("env.num_envs", 1) == 64);
  CHECK(c.real("env.dt") == Approx(0.1));
  CHECK(c.string("task") == "reach-avoid");
  CHECK(c.integers("env.hidden") == std::vector<int64_t>{64, 64});
  CHECK(c.origin("env.dt") == "defaults.toml");
}

TEST_CASE("config --set overrides with type checks", "[config]") {
  Config c = defaults();
  c.set("env.num_envs=128");
  c.set("env.dt=1");  // an integer widens to a float
  c.set("task=soccer-kick");
  c.set("env.hidden=[32]");
  CHECK(c.integer("env.num_envs") == 128);
  CHECK(c.real("env.dt") == Approx(1.0));
  CHECK(c.string("task") == "soccer-kick");
  CHECK(c.integers("env.hidden") == std::vector<int64_t>{32});
  CHECK(c.origin("env.num_envs") == "--set env.num_envs=128");
  CHECK_THROWS_WITH(c.set("env.num_envs=1.5"),
                    Contains("env.num_envs") && Contains("must be an integer"));
  CHECK_THROWS_WITH(c.set("env.bogus=1"), Contains("unknown config key 'env.bogus'"));
  CHECK_THROWS_WITH(c.set("novalue"), Contains("expected key=value"));
  CHECK_THROWS_WITH(c.set("env.evaluate=maybe"), Contains("must be a boolean"));
}

TEST_CASE("config range errors name the key and its origin", "[config]") {
  Config c = defaults();
  c.set("env.num_envs=-4");
  CHECK_THROWS_WITH(c.integer("env.num_envs", 1), Contains("env.num_envs") &&
                                                      Contains("--set env.num_envs=-4") &&
                                                      Contains("at least 1"));
  // Small bounds are printed as written, not rounded to "0.000000".
  c.set("env.dt=1e-10");
  CHECK_THROWS_WITH(c.real("env.dt", 1e-8, 1.0), Contains("= 1e-10 must be at least 1e-08"));
  c.set("env.dt=2.5");
  CHECK_THROWS_WITH(c.real("env.dt", 1e-8, 1.0), Contains("= 2.5 must be at most 1"));
}

TEST_CASE("config overlay rejects unknown keys and malformed TOML", "[config]") {
  Config c = defaults();
  CHECK_THROWS_WITH(c.overlay_string("[env]\nnum_env = 3\n", "user.toml"),
                    Contains("user.toml") && Contains("unknown config key 'env.num_env'"));
  CHECK_THROWS_WITH(c.overlay_string("[env\nnum_envs = 3\n", "bad.toml"),
                    Contains("bad.toml:1") && Contains("malformed TOML"));
  CHECK_THROWS_WITH(Config::from_file("/nonexistent/x.toml"), Contains("/nonexistent/x.toml"));
  c.overlay_string("[env]\nnum_envs = 8\n", "user.toml");
  CHECK(c.integer("env.num_envs") == 8);
  CHECK(c.origin("env.num_envs") == "user.toml");
}

TEST_CASE("config round-trips through its TOML text", "[config]") {
  Config c = defaults();
  c.set("env.num_envs=7");
  Config back = Config::from_string(c.to_toml(), "resolved.toml");
  CHECK(back.integer("env.num_envs") == 7);
  CHECK(back.integers("env.hidden") == std::vector<int64_t>{64, 64});
}

namespace {

// A fresh directory of its own per test (ctest -j runs tests side by side).
struct TempDir {
  std::filesystem::path path;
  TempDir() {
    std::string tmpl =
        (std::filesystem::temp_directory_path() / "ogmp_config_test_XXXXXX").string();
    REQUIRE(mkdtemp(tmpl.data()) != nullptr);
    path = tmpl;
  }
  ~TempDir() { std::filesystem::remove_all(path); }
  std::filesystem::path write(const std::string& name, const std::string& text) const {
    std::ofstream(path / name) << text;
    return path / name;
  }
};

}  // namespace

TEST_CASE("config base files: the base first, the file laid over it", "[config][base]") {
  const TempDir dir;
  dir.write(
      "shared.toml",
      "robot = \"r1\"\n[env]\nnum_envs = 64\ndt = 0.1\n[robots.r1]\nspeed = 0.8\nheight = 0.5\n");
  dir.write("middle.toml",
            "base = \"shared.toml\"\n[env]\nnum_envs = 16\n[robots.r1]\nspeed = 1.0\n");
  const auto task = dir.write(
      "task.toml",
      "base = \"middle.toml\"\ntask = \"t\"\n[env]\ndt = 0.05\n[robots.r2]\nspeed = 2.0\n");
  Config c = Config::from_file(task);
  CHECK(c.string("task") == "t");          // a key of the file's own
  CHECK(c.string("robot") == "r1");        // the base's
  CHECK(c.integer("env.num_envs") == 16);  // the middle file's change
  CHECK(c.real("env.dt") == 0.05);         // the task's change
  CHECK(c.real("robots.r1.speed") == 1.0);
  CHECK(c.real("robots.r1.height") == 0.5);
  CHECK(c.real("robots.r2.speed") == 2.0);  // a table of the file's own
  CHECK_FALSE(c.has("base"));               // resolved: no `base` left
  CHECK(c.origin("env.num_envs") == (dir.path / "middle.toml").string());
  CHECK(c.origin("robots.r1.height") == (dir.path / "shared.toml").string());
  // The resolved text holds every key and loads back to the same table without its bases.
  const Config back = Config::from_string(c.to_toml(), "config.toml");
  CHECK(back.to_toml() == c.to_toml());
  // The resolved defaults are the schema: overlays may only name their keys.
  CHECK_THROWS_WITH(c.set("env.threads=2"), Contains("unknown config key 'env.threads'"));
  CHECK_THROWS_WITH(c.overlay_string("base = \"shared.toml\"\n", "user.toml"),
                    Contains("unknown config key 'base'"));
  c.set("robots.r1.height=0.7");
  CHECK(c.real("robots.r1.height") == 0.7);
}

TEST_CASE("config base files: a wrong type against the base is named with the file",
          "[config][base][bad_input]") {
  const TempDir dir;
  dir.write("shared.toml", "[env]\nnum_envs = 64\n");
  const auto task = dir.write("task.toml", "base = \"shared.toml\"\n[env]\nnum_envs = \"many\"\n");
  CHECK_THROWS_WITH(Config::from_file(task),
                    Contains("task.toml") && Contains("env.num_envs") && Contains("an integer"));
  const auto table = dir.write("table.toml", "base = \"shared.toml\"\nenv = 3\n");
  CHECK_THROWS_WITH(Config::from_file(table), Contains("table.toml") && Contains("'env'"));
}

TEST_CASE("config base files: a missing base or a cycle is named", "[config][base][bad_input]") {
  const TempDir dir;
  const auto missing = dir.write("task.toml", "base = \"nowhere.toml\"\n");
  CHECK_THROWS_WITH(Config::from_file(missing),
                    Contains("task.toml") && Contains("nowhere.toml") && Contains("base file"));
  dir.write("a.toml", "base = \"b.toml\"\nx = 1\n");
  dir.write("b.toml", "base = \"c.toml\"\n");
  const auto c = dir.write("c.toml", "base = \"a.toml\"\n");
  CHECK_THROWS_WITH(Config::from_file(c),
                    Contains("cycle") && Contains("a.toml") && Contains("b.toml"));
  const auto self = dir.write("self.toml", "base = \"self.toml\"\n");
  CHECK_THROWS_WITH(Config::from_file(self), Contains("self.toml") && Contains("cycle"));
  const auto bad = dir.write("bad.toml", "base = 3\n");
  CHECK_THROWS_WITH(Config::from_file(bad),
                    Contains("bad.toml") && Contains("'base' must be a string"));
}

TEST_CASE("config refuses nan and inf at read time, naming the key and its origin", "[config]") {
  Config c = Config::from_string(R"(
[ppo]
entropy_coef = 0.01
desired_kl = 0.01
[termination]
base_rho = [0.1, 0.2, 0.3]
)",
                                 "defaults.toml");
  c.set("ppo.entropy_coef=inf");
  CHECK_THROWS_WITH(
      c.real("ppo.entropy_coef", 0.0),
      Contains(
          "'ppo.entropy_coef' (from --set ppo.entropy_coef=inf) = inf is not a finite number"));
  c.set("ppo.desired_kl=inf");
  CHECK_THROWS_WITH(c.real("ppo.desired_kl", 1e-8),
                    Contains("'ppo.desired_kl'") && Contains("is not a finite number"));
  c.set("ppo.desired_kl=nan");
  CHECK_THROWS_WITH(c.real("ppo.desired_kl", 1e-8, 1.0), Contains("= nan is not a finite number"));
  c.set("termination.base_rho=[nan,nan,nan]");
  CHECK_THROWS_WITH(
      c.reals("termination.base_rho"),
      Contains(
          "'termination.base_rho' (from --set termination.base_rho=[nan,nan,nan]) entry 1 = nan "
          "is not a finite number"));
  c.overlay_string("[termination]\nbase_rho = [0.1, -inf, 0.3]\n", "user.toml");
  CHECK_THROWS_WITH(c.reals("termination.base_rho"),
                    Contains("(from user.toml) entry 2 = -inf is not a finite number"));
}

TEST_CASE("config integers beyond their range are refused, not truncated", "[config]") {
  Config c = Config::from_string("[oracle]\nranks = [1, 2, 3]\nsteps = 5\n", "defaults.toml");
  c.set("oracle.ranks=[1, 4294967297, 3]");  // 2^32 + 1 would be 1 as an int
  CHECK_THROWS_WITH(c.integers("oracle.ranks"),
                    Contains("'oracle.ranks'") &&
                        Contains("entry 2 = 4294967297: entries must be at most 2147483647"));
  c.set("oracle.ranks=[1, -4294967297, 3]");
  CHECK_THROWS_WITH(c.integers("oracle.ranks"), Contains("entries must be at least -2147483648"));
  // Beyond 64 bits the value is not TOML: the message says so instead of "got a string".
  CHECK_THROWS_WITH(
      c.set("oracle.steps=99999999999999999999"),
      Contains("config key 'oracle.steps' must be an integer, got '99999999999999999999'"));
  c.set("oracle.steps=9223372036854775807");
  CHECK_THROWS_WITH(c.integer("oracle.steps", 1, 1000), Contains("must be at most 1000"));
}

TEST_CASE("config --set values cannot hold a newline or NUL", "[config]") {
  Config c = defaults();
  // The newline used to inject a second key into the resolved config.
  CHECK_THROWS_WITH(c.set("task=soccer-kick\nenv.num_envs=1"),
                    Contains("--set task=...: a value cannot contain a newline"));
  CHECK_THROWS_WITH(c.set("task=soccer-kick\r"),
                    Contains("cannot contain a newline, carriage return or NUL"));
  CHECK_THROWS_WITH(c.set(std::string("task=a\0b", 8)), Contains("NUL"));
  CHECK(c.string("task") == "reach-avoid");
  CHECK(c.integer("env.num_envs") == 64);
}
