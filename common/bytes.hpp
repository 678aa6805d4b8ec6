#pragma once
// Byte-exact serialisation of plain arrays, for saving and restoring env state on resume.
#include <Eigen/Core>
#include <cstring>
#include <string>
#include <string_view>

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
    raw(&v, sizeof(T));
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
    raw(&v, sizeof(T));
    return *this;
  }
  bool done() const { return pos_ == bytes_.size(); }

 private:
  void raw(void* p, size_t n) {
    if (pos_ + n > bytes_.size()) throw Error(what_ + ": saved state is truncated");
    std::memcpy(p, bytes_.data() + pos_, n);
    pos_ += n;
  }
  std::string_view bytes_;
  std::string what_;
  size_t pos_ = 0;
};

}  // namespace ogmp
