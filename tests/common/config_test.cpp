#include "common/config.hpp"

#include <catch2/catch.hpp>

#include "common/error.hpp"

using ogmp::Config;
using Catch::Matchers::Contains;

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
  CHECK_THROWS_WITH(c.set("env.num_envs=1.5"), Contains("env.num_envs") && Contains("must be an integer"));
  CHECK_THROWS_WITH(c.set("env.bogus=1"), Contains("unknown config key 'env.bogus'"));
  CHECK_THROWS_WITH(c.set("novalue"), Contains("expected key=value"));
  CHECK_THROWS_WITH(c.set("env.evaluate=maybe"), Contains("must be a boolean"));
}

TEST_CASE("config range errors name the key and its origin", "[config]") {
  Config c = defaults();
  c.set("env.num_envs=-4");
  CHECK_THROWS_WITH(c.integer("env.num_envs", 1),
                    Contains("env.num_envs") && Contains("--set env.num_envs=-4") && Contains("at least 1"));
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
  CHECK_THROWS_WITH(c.real("ppo.entropy_coef", 0.0),
                    Contains("'ppo.entropy_coef' (from --set ppo.entropy_coef=inf) = inf is not a finite number"));
  c.set("ppo.desired_kl=inf");
  CHECK_THROWS_WITH(c.real("ppo.desired_kl", 1e-8), Contains("'ppo.desired_kl'") && Contains("is not a finite number"));
  c.set("ppo.desired_kl=nan");
  CHECK_THROWS_WITH(c.real("ppo.desired_kl", 1e-8, 1.0), Contains("= nan is not a finite number"));
  c.set("termination.base_rho=[nan,nan,nan]");
  CHECK_THROWS_WITH(c.reals("termination.base_rho"),
                    Contains("'termination.base_rho' (from --set termination.base_rho=[nan,nan,nan]) entry 1 = nan "
                             "is not a finite number"));
  c.overlay_string("[termination]\nbase_rho = [0.1, -inf, 0.3]\n", "user.toml");
  CHECK_THROWS_WITH(c.reals("termination.base_rho"), Contains("(from user.toml) entry 2 = -inf is not a finite number"));
}

TEST_CASE("config integers beyond their range are refused, not truncated", "[config]") {
  Config c = Config::from_string("[oracle]\nranks = [1, 2, 3]\nsteps = 5\n", "defaults.toml");
  c.set("oracle.ranks=[1, 4294967297, 3]");  // 2^32 + 1 would be 1 as an int
  CHECK_THROWS_WITH(c.integers("oracle.ranks"),
                    Contains("'oracle.ranks'") && Contains("entry 2 = 4294967297: entries must be at most 2147483647"));
  c.set("oracle.ranks=[1, -4294967297, 3]");
  CHECK_THROWS_WITH(c.integers("oracle.ranks"), Contains("entries must be at least -2147483648"));
  // Beyond 64 bits the value is not TOML: the message says so instead of "got a string".
  CHECK_THROWS_WITH(c.set("oracle.steps=99999999999999999999"),
                    Contains("config key 'oracle.steps' must be an integer, got '99999999999999999999'"));
  c.set("oracle.steps=9223372036854775807");
  CHECK_THROWS_WITH(c.integer("oracle.steps", 1, 1000), Contains("must be at most 1000"));
}

TEST_CASE("config --set values cannot hold a newline or NUL", "[config]") {
  Config c = defaults();
  // The newline used to inject a second key into the resolved config.
  CHECK_THROWS_WITH(c.set("task=soccer-kick\nenv.num_envs=1"),
                    Contains("--set task=...: a value cannot contain a newline"));
  CHECK_THROWS_WITH(c.set("task=soccer-kick\r"), Contains("cannot contain a newline, carriage return or NUL"));
  CHECK_THROWS_WITH(c.set(std::string("task=a\0b", 8)), Contains("NUL"));
  CHECK(c.string("task") == "reach-avoid");
  CHECK(c.integer("env.num_envs") == 64);
}
