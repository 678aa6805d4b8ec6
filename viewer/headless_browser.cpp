#include "viewer/headless_browser.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "common/error.hpp"

namespace ogmp::viewer {
namespace {

namespace fs = std::filesystem;

// A fresh profile folder, removed when it goes out of scope.
struct TempDir {
  fs::path path;
  TempDir() {
    std::string pattern = (fs::temp_directory_path() / "ogmp-chromium-XXXXXX").string();
    if (!mkdtemp(pattern.data()))
      throw Error("cannot create a temporary folder for Chromium: " +
                  std::string(std::strerror(errno)));
    path = pattern;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

// Runs argv; returns its exit status and stdout. stderr (Chromium's logging) goes to `log`.
int run(const std::vector<std::string>& argv, std::string& out, const fs::path& log) {
  int fds[2];
  if (pipe(fds) != 0) throw Error("pipe: " + std::string(std::strerror(errno)));
  const pid_t pid = fork();
  if (pid < 0) throw Error("fork: " + std::string(std::strerror(errno)));
  if (pid == 0) {
    dup2(fds[1], 1);
    const int err = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (err >= 0) dup2(err, 2);
    const int null = open("/dev/null", O_RDONLY);
    if (null >= 0) dup2(null, 0);
    close(fds[0]);
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    execv(args[0], args.data());
    _exit(127);
  }
  close(fds[1]);
  char buf[65536];
  for (ssize_t n; (n = read(fds[0], buf, sizeof buf)) > 0;) out.append(buf, size_t(n));
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

std::string tail_of(const fs::path& log) {
  FILE* f = std::fopen(log.c_str(), "r");
  if (!f) return "";
  std::string text;
  char buf[4096];
  while (size_t n = std::fread(buf, 1, sizeof buf, f)) text.append(buf, n);
  std::fclose(f);
  return text.size() > 2000 ? text.substr(text.size() - 2000) : text;
}

std::string run_chromium(const std::vector<std::string>& extra, const fs::path& page,
                         const std::string& hash, int width, int height) {
  if (!fs::is_regular_file(page)) throw Error("page '" + page.string() + "' does not exist");
  const fs::path chromium = find_chromium();
  TempDir profile;
  // As root Chromium refuses its sandbox; everything that would reach the network is off.
  std::vector<std::string> argv = {
      chromium.string(),
      "--headless",
      "--no-sandbox",
      "--disable-gpu",
      "--enable-unsafe-swiftshader",
      "--use-angle=swiftshader",
      "--disable-quic",
      "--no-first-run",
      "--disable-background-networking",
      "--disable-component-update",
      "--disable-sync",
      "--disable-extensions",
      "--hide-scrollbars",
      "--mute-audio",
      "--user-data-dir=" + profile.path.string(),
      "--window-size=" + std::to_string(width) + "," + std::to_string(height)};
  argv.insert(argv.end(), extra.begin(), extra.end());
  argv.push_back(file_url(page, hash));
  std::string out;
  const fs::path log = profile.path / "chromium.log";
  const int status = run(argv, out, log);
  if (status != 0) {
    throw Error("Chromium (" + chromium.string() + ") failed with status " +
                std::to_string(status) + " on '" + page.string() + "':\n" + tail_of(log));
  }
  return out;
}

}  // namespace

fs::path find_chromium() {
  if (const char* c = std::getenv("OGMP_CHROMIUM"); c && *c) {
    if (access(c, X_OK) == 0) return c;
    throw Error("OGMP_CHROMIUM='" + std::string(c) + "' is not an executable");
  }
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/bin:/bin";
  for (const char* name : {"chromium", "chromium-browser", "google-chrome"}) {
    size_t start = 0;
    while (start <= dirs.size()) {
      const size_t end = dirs.find(':', start);
      const fs::path candidate = fs::path(dirs.substr(start, end - start)) / name;
      if (access(candidate.c_str(), X_OK) == 0) return candidate;
      if (end == std::string::npos) break;
      start = end + 1;
    }
  }
  throw Error(
      "headless Chromium is needed to render pictures of a replay and none is installed: "
      "apt-get install chromium (tools/bootstrap.sh installs it), or set OGMP_CHROMIUM to a "
      "Chromium binary");
}

std::string file_url(const fs::path& page, const std::string& hash) {
  const std::string path = fs::absolute(page).lexically_normal().string();
  std::string url = "file://";
  static const char* hex = "0123456789ABCDEF";
  for (const unsigned char c : path) {
    if (std::isalnum(c) || std::strchr("/-._~", c)) {
      url += char(c);
    } else {
      url += '%';
      url += hex[c >> 4];
      url += hex[c & 15];
    }
  }
  if (!hash.empty()) url += "#" + hash;
  return url;
}

std::string screenshot(const fs::path& page, const std::string& hash, int width, int height,
                       const fs::path& png) {
  fs::remove(png);
  std::string dom = run_chromium({"--screenshot=" + fs::absolute(png).string(), "--dump-dom"}, page,
                                 hash, width, height);
  if (!fs::is_regular_file(png))
    throw Error("Chromium wrote no screenshot of '" + page.string() + "'");
  return dom;
}

std::string replay_page_problems(const std::string& dom) {
  const std::string open = "<pre id=\"console-errors\" class=\"hidden\">";
  const size_t at = dom.find(open);
  if (at != std::string::npos) {
    const size_t end = dom.find("</pre>", at);
    const std::string log = dom.substr(
        at + open.size(), end == std::string::npos ? std::string::npos : end - at - open.size());
    if (!log.empty()) return log;
  }
  if (dom.find("data-ready=\"1\"") == std::string::npos)
    return "the page did not finish drawing (no data-ready)";
  return "";
}

}  // namespace ogmp::viewer
