#include "common/file_checks.hpp"

#include "common/error.hpp"

namespace ogmp {

std::string file_kind(const std::filesystem::path& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status s = fs::status(path, ec);
  switch (s.type()) {
    case fs::file_type::regular:
      return "a regular file";
    case fs::file_type::directory:
      return "a directory";
    case fs::file_type::fifo:
      return "a FIFO (named pipe)";
    case fs::file_type::socket:
      return "a socket";
    case fs::file_type::character:
      return "a character device";
    case fs::file_type::block:
      return "a block device";
    case fs::file_type::not_found:
      return "missing";
    default:
      return ec ? "unreadable (" + ec.message() + ")" : "not a regular file";
  }
}

uint64_t require_regular_file(const std::filesystem::path& path, const std::string& what,
                              uint64_t max_bytes) {
  const std::string kind = file_kind(path);
  const std::string named = what + " '" + path.string() + "'";
  if (kind == "missing") throw Error(named + " not found");
  if (kind != "a regular file") throw Error(named + " is " + kind + ", not a file");
  std::error_code ec;
  const uint64_t size = std::filesystem::file_size(path, ec);
  if (ec) throw Error(named + ": cannot read its size: " + ec.message());
  if (size > max_bytes) {
    throw Error(named + " is " + std::to_string(size) + " bytes, more than the " +
                std::to_string(max_bytes) + " a " + what + " can be");
  }
  return size;
}

}  // namespace ogmp
