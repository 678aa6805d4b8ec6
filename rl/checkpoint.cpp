#include "rl/checkpoint.hpp"

#include "common/error.hpp"
#include "common/file_checks.hpp"
#include "common/files.hpp"

namespace ogmp::rl {
namespace {

constexpr char kMagic[8] = {'O', 'G', 'M', 'P', 'C', 'K', 'P', 'T'};
constexpr uint32_t kVersion = 1;

template <typename T>
void append(std::string& out, T v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof(T));
}

}  // namespace

const std::string& Checkpoint::get(const std::string& name) const {
  auto it = sections_.find(name);
  if (it == sections_.end()) {
    throw Error("checkpoint '" + source_.string() + "' has no section '" + name + "'");
  }
  return it->second;
}

void Checkpoint::size_mismatch(const std::string& name, size_t got, size_t want) const {
  throw Error("checkpoint '" + source_.string() + "': section '" + name + "' holds " +
              std::to_string(got) + " bytes, expected " + std::to_string(want) +
              " (was it written for another network or task?)");
}

void Checkpoint::write(const std::filesystem::path& file) const {
  std::string out(kMagic, sizeof(kMagic));
  append(out, kVersion);
  append(out, static_cast<uint32_t>(sections_.size()));
  for (const auto& [name, bytes] : sections_) {
    append(out, static_cast<uint32_t>(name.size()));
    out += name;
    append(out, static_cast<uint64_t>(bytes.size()));
    out += bytes;
  }
  append(out, fnv1a64(out.data(), out.size()));
  write_file_atomic(file, out);
}

Checkpoint Checkpoint::read(const std::filesystem::path& file) {
  require_regular_file(file, "checkpoint", kMaxBytes);
  return parse(read_file(file), file);
}

Checkpoint Checkpoint::parse(std::string_view data, const std::filesystem::path& file) {
  const std::string where = "checkpoint '" + file.string() + "'";
  size_t pos = 0;
  auto need = [&](size_t n) {
    if (data.size() < pos + n + sizeof(uint64_t)) throw Error(where + " is truncated");
  };
  auto take = [&](auto& v) {
    need(sizeof(v));
    std::memcpy(&v, data.data() + pos, sizeof(v));
    pos += sizeof(v);
  };
  need(sizeof(kMagic));
  if (std::memcmp(data.data(), kMagic, sizeof(kMagic)) != 0)
    throw Error(where + " is not an ogmp checkpoint");
  pos = sizeof(kMagic);
  uint32_t version = 0, count = 0;
  take(version);
  if (version != kVersion)
    throw Error(where + " has format version " + std::to_string(version) + ", expected " +
                std::to_string(kVersion));
  take(count);
  Checkpoint ck;
  ck.source_ = file;
  for (uint32_t s = 0; s < count; ++s) {
    uint32_t name_len = 0;
    take(name_len);
    need(name_len);
    std::string name(data.substr(pos, name_len));
    pos += name_len;
    uint64_t len = 0;
    take(len);
    if (len > data.size()) throw Error(where + " is truncated");
    need(static_cast<size_t>(len));
    ck.sections_[name] = std::string(data.substr(pos, static_cast<size_t>(len)));
    pos += static_cast<size_t>(len);
  }
  if (data.size() != pos + sizeof(uint64_t))
    throw Error(where + " is truncated or has trailing bytes");
  uint64_t stored = 0;
  std::memcpy(&stored, data.data() + pos, sizeof(stored));
  if (stored != fnv1a64(data.data(), pos)) throw Error(where + " is corrupt (checksum mismatch)");
  return ck;
}

}  // namespace ogmp::rl
