#include "rl/checkpoint_files.hpp"

#include <algorithm>
#include <cstdio>
#include <vector>

#include "common/error.hpp"
#include "rl/checkpoint.hpp"

namespace fs = std::filesystem;

namespace ogmp::rl {
namespace {

// The N of iter_N.ckpt, or -1 for any other name.
long long iteration_of(const fs::path& p) {
  const std::string name = p.filename().string();
  if (name.rfind("iter_", 0) != 0 || p.extension() != ".ckpt") return -1;
  const std::string digits = name.substr(5, name.size() - 5 - 5);
  if (digits.empty() || digits.size() > 12 ||
      digits.find_first_not_of("0123456789") != std::string::npos)
    return -1;
  return std::stoll(digits);
}

bool reads(const fs::path& p, std::string* why) {
  try {
    Checkpoint::read(p);
    return true;
  } catch (const Error& e) {
    if (why) *why = e.what();
    return false;
  }
}

// The run's iter_N.ckpt files, highest N first.
std::vector<fs::path> iteration_files(const fs::path& run_dir) {
  std::vector<fs::path> out;
  for (auto& [n, p] : iteration_checkpoints(run_dir)) out.push_back(std::move(p));
  std::reverse(out.begin(), out.end());
  return out;
}

}  // namespace

std::vector<std::pair<long long, fs::path>> iteration_checkpoints(const fs::path& run_dir) {
  std::vector<std::pair<long long, fs::path>> found;
  std::error_code ec;
  const fs::path dir = run_dir / "checkpoints";
  if (fs::is_directory(dir)) {
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
      const long long n = iteration_of(entry.path());
      if (n >= 0 && entry.is_regular_file()) found.emplace_back(n, entry.path());
    }
  }
  std::sort(found.begin(), found.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  return found;
}

long long checkpoint_iteration(const fs::path& checkpoint) {
  const Checkpoint ck = Checkpoint::read(checkpoint);
  Eigen::Matrix<long long, 3, 1> counters;
  ck.get_array("counters", counters);
  return counters[2];
}

fs::path iteration_checkpoint(const fs::path& run_dir, int iteration) {
  char name[32];
  std::snprintf(name, sizeof(name), "iter_%06d.ckpt", iteration);
  return run_dir / "checkpoints" / name;
}

void publish_latest(const fs::path& run_dir, const fs::path& checkpoint) {
  const fs::path latest = run_dir / "checkpoints" / "latest.ckpt";
  const fs::path tmp = run_dir / "checkpoints" / "latest.ckpt.tmp";
  std::error_code ec;
  fs::remove(tmp, ec);
  fs::create_hard_link(checkpoint, tmp, ec);
  if (ec) {
    ec.clear();
    fs::copy_file(checkpoint, tmp, fs::copy_options::overwrite_existing, ec);
    if (ec) throw Error("cannot write '" + tmp.string() + "': " + ec.message());
  }
  fs::rename(tmp, latest, ec);
  if (ec)
    throw Error("cannot rename '" + tmp.string() + "' to '" + latest.string() +
                "': " + ec.message());
}

std::optional<fs::path> find_intact_checkpoint(const fs::path& run_dir, std::string* warning) {
  const fs::path latest = run_dir / "checkpoints" / "latest.ckpt";
  std::string why;
  if (fs::is_regular_file(latest)) {
    if (reads(latest, &why)) return latest;
  } else {
    why = latest.string();  // (built in steps: GCC 12 warns falsely on "'" + path + "...")
    why.insert(0, 1, '\'');
    why += "' is missing";
  }
  for (const fs::path& p : iteration_files(run_dir)) {
    if (!reads(p, nullptr)) continue;
    if (warning) *warning = why + "; using " + p.filename().string() + " instead";
    return p;
  }
  return std::nullopt;
}

std::vector<std::string> damaged_checkpoints(const fs::path& run_dir) {
  std::vector<fs::path> files = iteration_files(run_dir);
  const fs::path latest = run_dir / "checkpoints" / "latest.ckpt";
  if (fs::is_regular_file(latest)) files.insert(files.begin(), latest);
  std::vector<std::string> out;
  for (const fs::path& p : files) {
    std::string why;
    if (!reads(p, &why)) out.push_back(p.filename().string() + ": " + why);
  }
  return out;
}

}  // namespace ogmp::rl
