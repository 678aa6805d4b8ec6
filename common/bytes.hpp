#pragma once
// Byte-exact serialisation of plain arrays, for saving and restoring env state on resume.
#include <Eigen/Core>
#include <cstring>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "common/error.hpp"

namespace ogmp {

class ByteWriter {
 public:
  template <typename Derived>
  ByteWriter& array(const Eigen::DenseBase<Derived>& a) {
    const typename Derived::PlainObject plain = a.derived();
    const auto size = static_cast<uint64_t>(plain.size());
    raw(&size, sizeof(size));
    raw(plain.data(), static_cast<size_t>(plain.size()) * sizeof(typename Derived::Scalar));
    return *this;
  }
  template <typename T>
  ByteWriter& value(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    raw(&v, sizeof(T));
    return *this;
  }
  // A length-prefixed run of plain values (ByteReader::vector reads it back).
  template <typename T>
  ByteWriter& vector(const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto size = static_cast<uint64_t>(v.size());
    raw(&size, sizeof(size));
    raw(v.data(), v.size() * sizeof(T));
    return *this;
  }
  // Length-prefixed bytes (a nested state).
  ByteWriter& bytes(std::string_view b) {
    const auto size = static_cast<uint64_t>(b.size());
    raw(&size, sizeof(size));
    raw(b.data(), b.size());
    return *this;
  }
  std::string str() && { return std::move(out_); }
  const std::string& str() const& { return out_; }

 private:
  void raw(const void* p, size_t n) { out_.append(static_cast<const char*>(p), n); }
  std::string out_;
};

class ByteReader {
 public:
  ByteReader(std::string_view bytes, std::string what) : bytes_(bytes), what_(std::move(what)) {}

  // Reads into an array that already has the expected size.
  template <typename Derived>
  ByteReader& array(Eigen::DenseBase<Derived>& a) {
    uint64_t size = 0;
    raw(&size, sizeof(size));
    if (size != static_cast<uint64_t>(a.size())) {
      throw Error(what_ + ": saved array has " + std::to_string(size) + " entries, expected " +
                  std::to_string(a.size()));
    }
    raw(a.derived().data(), static_cast<size_t>(size) * sizeof(typename Derived::Scalar));
    return *this;
  }
  template <typename T>
  ByteReader& value(T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    raw(&v, sizeof(T));
    return *this;
  }
  // Reads what ByteWriter::vector wrote; more than `max_size` entries is refused (a damaged
  // length must not allocate gigabytes).
  template <typename T>
  ByteReader& vector(std::vector<T>& v, uint64_t max_size) {
    static_assert(std::is_trivially_copyable_v<T>);
    const uint64_t size = length(max_size, sizeof(T));
    v.resize(static_cast<size_t>(size));
    raw(v.data(), static_cast<size_t>(size) * sizeof(T));
    return *this;
  }
  // Reads what ByteWriter::bytes wrote, as a view into the bytes being read.
  ByteReader& bytes(std::string_view& b) {
    const uint64_t size = length(bytes_.size(), 1);
    b = bytes_.substr(pos_, static_cast<size_t>(size));
    pos_ += static_cast<size_t>(size);
    return *this;
  }
  bool done() const { return pos_ == bytes_.size(); }
  const std::string& what() const { return what_; }

 private:
  uint64_t length(uint64_t max_size, size_t entry_bytes) {
    uint64_t size = 0;
    raw(&size, sizeof(size));
    if (size > max_size) {
      throw Error(what_ + ": saved run of " + std::to_string(size) + " entries, at most " +
                  std::to_string(max_size) + " expected");
    }
    if (size > (bytes_.size() - pos_) / entry_bytes)
      throw Error(what_ + ": saved state is truncated");
    return size;
  }

  void raw(void* p, size_t n) {
    if (pos_ + n > bytes_.size()) throw Error(what_ + ": saved state is truncated");
    // An empty vector's data() may be null, and memcpy from or to null is undefined even for
    // 0 bytes (UBSan reported it on a pool state with no contacts).
    if (n == 0) return;
    std::memcpy(p, bytes_.data() + pos_, n);
    pos_ += n;
  }
  std::string_view bytes_;
  std::string what_;
  size_t pos_ = 0;
};

}  // namespace ogmp
