#include "rl/checkpoint.hpp"

#include <filesystem>
#include <fstream>

#include <catch2/catch.hpp>

#include "common/error.hpp"
#include "common/files.hpp"
#include "tests/support/temp_dir.hpp"

using namespace ogmp;
using Catch::Matchers::Contains;

TEST_CASE("checkpoints round-trip and reject damage", "[rl][checkpoint]") {
  const auto dir = test::scratch("checkpoint_test");
  std::filesystem::create_directories(dir);
  const auto file = dir / "a.ckpt";
  rl::Checkpoint ck;
  Eigen::VectorXf v(3);
  v << 1.5f, -2.0f, 3.25f;
  ck.put_array("v", v);
  ck.put("text", "hello");
  ck.write(file);
  CHECK_FALSE(std::filesystem::exists(file.string() + ".tmp"));

  const rl::Checkpoint back = rl::Checkpoint::read(file);
  Eigen::VectorXf w(3);
  back.get_array("v", w);
  CHECK(w == v);
  CHECK(back.get("text") == "hello");
  CHECK_THROWS_WITH(back.get("missing"), Contains("no section 'missing'"));
  Eigen::VectorXf wrong(4);
  CHECK_THROWS_WITH(back.get_array("v", wrong), Contains("section 'v'") && Contains("expected 16"));

  std::string bytes = read_file(file);
  write_file_atomic(dir / "truncated.ckpt", bytes.substr(0, bytes.size() - 5));
  CHECK_THROWS_WITH(rl::Checkpoint::read(dir / "truncated.ckpt"), Contains("truncated.ckpt") && Contains("truncated"));
  bytes[bytes.size() / 2] ^= 0x40;
  write_file_atomic(dir / "corrupt.ckpt", bytes);
  CHECK_THROWS_WITH(rl::Checkpoint::read(dir / "corrupt.ckpt"), Contains("corrupt"));
  write_file_atomic(dir / "other.ckpt", "not a checkpoint at all");
  CHECK_THROWS_WITH(rl::Checkpoint::read(dir / "other.ckpt"), Contains("not an ogmp checkpoint"));
  CHECK_THROWS_WITH(rl::Checkpoint::read(dir / "absent.ckpt"), Contains("absent.ckpt"));
  std::filesystem::remove_all(dir);
}
