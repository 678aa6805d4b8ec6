#pragma once
// A checkpoint is a list of named binary sections followed by a 64-bit FNV-1a checksum of
// everything before it. It is written atomically (temporary file, then rename); reading
// checks the magic, every length and the checksum, and names the file in any error.
#include <Eigen/Core>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>

namespace ogmp::rl {

class Checkpoint {
 public:
  void put(const std::string& name, std::string bytes) { sections_[name] = std::move(bytes); }
  template <typename Derived>
  void put_array(const std::string& name, const Eigen::DenseBase<Derived>& a) {
    using Scalar = typename Derived::Scalar;
    const typename Derived::PlainObject plain = a.derived();  // contiguous copy
    put(name, std::string(reinterpret_cast<const char*>(plain.data()),
                          static_cast<size_t>(plain.size()) * sizeof(Scalar)));
  }

  bool has(const std::string& name) const { return sections_.count(name) != 0; }
  const std::string& get(const std::string& name) const;
  // Reads a section into an array of known size; throws if the size differs.
  template <typename Derived>
  void get_array(const std::string& name, Eigen::DenseBase<Derived>& out) const {
    using Scalar = typename Derived::Scalar;
    const std::string& s = get(name);
    if (s.size() != static_cast<size_t>(out.size()) * sizeof(Scalar))
      size_mismatch(name, s.size(), out.size() * sizeof(Scalar));
    std::memcpy(out.derived().data(), s.data(), s.size());
  }

  void write(const std::filesystem::path& file) const;
  // Refuses a path that is not a regular file (naming what it is) and a file larger than
  // kMaxBytes from its size, before reading it; then parses it as parse() does.
  static Checkpoint read(const std::filesystem::path& file);
  // Parses checkpoint bytes; `source` names them in messages.
  static Checkpoint parse(std::string_view data, const std::filesystem::path& source);

  // The largest checkpoint read: far above any network and env state this project trains
  // (tens of MB), far below what a stray multi-gigabyte file would cost to read whole.
  static constexpr uint64_t kMaxBytes = uint64_t(2) << 30;

  const std::filesystem::path& source() const { return source_; }

 private:
  [[noreturn]] void size_mismatch(const std::string& name, size_t got, size_t want) const;

  std::map<std::string, std::string> sections_;
  std::filesystem::path source_;
};

}  // namespace ogmp::rl
