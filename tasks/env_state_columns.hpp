#pragma once
// Cutting and joining env states by env, for data-parallel runs (rl/vec_env.hpp, merge_states
// and slice_state): a state written with ByteWriter as a few arrays whose entries are env-major
// (`entry_bytes` gives each one's scalar size), then one array per env (scalars of
// `per_env_entry_bytes`), then `trailer_bytes` bytes that every env shares. The state of envs
// [0, a) joined with that of [a, b) is then byte for byte the state of [0, b).
#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "common/error.hpp"

namespace ogmp::tasks {

struct EnvStateColumns {
  std::vector<size_t> entry_bytes;  // the env-major arrays, in save order
  size_t per_env_entry_bytes = 0;   // the per-env arrays' scalar size
  size_t trailer_bytes = 0;

  struct Parsed {
    std::vector<std::string_view> arrays;   // payloads of the env-major arrays
    std::vector<std::string_view> per_env;  // each env's own array, with its size word
    std::string_view trailer;
  };

  Parsed parse(std::string_view bytes, int envs, const std::string& what) const {
    Parsed p;
    size_t pos = 0;
    const auto take = [&](size_t n) {
      if (pos + n > bytes.size()) throw Error(what + ": saved state is truncated");
      std::string_view v = bytes.substr(pos, n);
      pos += n;
      return v;
    };
    const auto size_word = [&] {
      uint64_t n = 0;
      std::memcpy(&n, take(sizeof(n)).data(), sizeof(n));
      return n;
    };
    for (size_t b : entry_bytes) p.arrays.push_back(take(size_word() * b));
    for (int e = 0; e < envs; ++e) {
      const size_t start = pos;
      take(size_word() * per_env_entry_bytes);
      p.per_env.push_back(bytes.substr(start, pos - start));
    }
    p.trailer = take(trailer_bytes);
    if (pos != bytes.size()) throw Error(what + ": unexpected trailing bytes in the saved state");
    return p;
  }

  // The state of the envs of all parts, in order; parts[k] holds envs[k] envs.
  std::string merge(const std::vector<std::string>& parts, std::span<const int> envs,
                    const std::string& what) const {
    std::vector<Parsed> ps;
    for (size_t k = 0; k < parts.size(); ++k) ps.push_back(parse(parts[k], envs[k], what));
    std::string out;
    for (size_t f = 0; f < entry_bytes.size(); ++f) {
      uint64_t entries = 0;
      for (const Parsed& p : ps) entries += p.arrays[f].size() / entry_bytes[f];
      out.append(reinterpret_cast<const char*>(&entries), sizeof(entries));
      for (const Parsed& p : ps) out.append(p.arrays[f]);
    }
    for (const Parsed& p : ps)
      for (std::string_view v : p.per_env) out.append(v);
    for (const Parsed& p : ps) {
      if (p.trailer != ps.front().trailer) throw Error(what + ": the ranks' shared state differs");
    }
    out.append(ps.front().trailer);
    return out;
  }

  // The state of envs [first, first + count) of a state holding `total` envs.
  std::string slice(std::string_view whole, int total, int first, int count,
                    const std::string& what) const {
    const Parsed p = parse(whole, total, what);
    std::string out;
    for (size_t f = 0; f < entry_bytes.size(); ++f) {
      const size_t per_env = p.arrays[f].size() / static_cast<size_t>(total);
      const auto entries = static_cast<uint64_t>(per_env / entry_bytes[f] * count);
      out.append(reinterpret_cast<const char*>(&entries), sizeof(entries));
      out.append(p.arrays[f].substr(per_env * first, per_env * count));
    }
    for (int e = first; e < first + count; ++e) out.append(p.per_env[static_cast<size_t>(e)]);
    out.append(p.trailer);
    return out;
  }
};

}  // namespace ogmp::tasks
