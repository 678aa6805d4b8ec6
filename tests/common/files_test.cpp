// File writes that fail say why, and a directory lock keeps a second holder out.
#include "common/files.hpp"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <csignal>
#include <cstring>
#include <string>

#include "common/dir_lock.hpp"
#include "common/error.hpp"
#include "common/stop_request.hpp"
#include "tests/support/temp_dir.hpp"

using namespace ogmp;
using Catch::Matchers::Contains;

TEST_CASE("write_file_atomic reports the reason a write failed", "[common][files]") {
  test::TempDir dir("files");
  write_file_atomic(dir / "a.txt", "hello");
  CHECK(read_file(dir / "a.txt") == "hello");
  CHECK_FALSE(std::filesystem::exists(dir / "a.txt.tmp"));
  // A file size limit makes the write fail as a full disk would, in a child so that the limit
  // does not outlive the check; the child reports the message through a pipe.
  int fds[2];
  REQUIRE(pipe(fds) == 0);
  const pid_t pid = fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    std::signal(SIGXFSZ, SIG_IGN);
    rlimit lim{4096, 4096};
    setrlimit(RLIMIT_FSIZE, &lim);
    std::string msg = "no error";
    try {
      write_file_atomic(dir / "big.bin", std::string(100000, 'x'));
    } catch (const Error& e) {
      msg = e.what();
    }
    (void)!write(fds[1], msg.data(), msg.size());
    _exit(0);
  }
  close(fds[1]);
  char buf[512] = {};
  const ssize_t n = read(fds[0], buf, sizeof(buf) - 1);
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  const std::string msg(buf, n > 0 ? static_cast<size_t>(n) : 0);
  CHECK_THAT(msg, Contains("big.bin") && Contains(std::strerror(EFBIG)));
  CHECK_FALSE(std::filesystem::exists(dir / "big.bin.tmp"));  // the partial file is gone
  CHECK_FALSE(std::filesystem::exists(dir / "big.bin"));
  CHECK_THROWS_WITH(write_file_atomic(dir / "a.txt/below", "x"), Contains("a.txt"));
}

TEST_CASE("a directory lock refuses a second holder and names the first", "[common][files]") {
  test::TempDir dir("lock");
  {
    DirLock first(dir.path(), "train in");
    CHECK_THROWS_WITH(DirLock(dir.path(), "resume"), Contains("is in use") &&
                                                         Contains(std::to_string(getpid())) &&
                                                         Contains("resume"));
  }
  DirLock again(dir.path(), "train in");  // released with the first
}

TEST_CASE("SIGTERM and SIGINT become a stop request", "[common][files]") {
  install_stop_request_handlers();
  clear_stop_request();
  CHECK(stop_requested() == 0);
  std::raise(SIGTERM);
  CHECK(stop_requested() == SIGTERM);
  clear_stop_request();
  install_stop_request_handlers();  // the handler restored the default action; re-arm
  std::raise(SIGINT);
  CHECK(stop_requested() == SIGINT);
  clear_stop_request();
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
}
