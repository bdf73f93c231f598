// Typed errors of hairgan (STYLE.md habit 4).
//
// Every library function reports failure by throwing one of these; only `main` catches. The message
// names the file, field or value at fault so that a user can act on it without a debugger.
//   InvalidArgument  a caller passed a value outside its documented range (a usage error).
//   IoError          the operating system refused a read or write (missing file, full disk, ...).
//   FormatError      a file was read but its content is malformed; names the file and byte offset.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

namespace hairgan {

// Base of all hairgan errors.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

class InvalidArgument : public Error {
 public:
  explicit InvalidArgument(const std::string& message) : Error(message) {}
};

class IoError : public Error {
 public:
  explicit IoError(const std::string& message) : Error(message) {}
};

// A malformed file. `offset` is the byte offset at which the problem was found (-1 when the problem
// is not tied to one place, e.g. a bad file extension). The message reads
// "<path>: byte <offset>: <problem>".
class FormatError : public Error {
 public:
  FormatError(const std::string& path, int64_t offset, const std::string& problem);
  const std::string& path() const { return path_; }
  int64_t offset() const { return offset_; }

 private:
  std::string path_;
  int64_t offset_;
};

// Throws InvalidArgument(message) when `condition` is false. For option checks (`Check()` methods).
inline void CheckArgument(bool condition, const std::string& message) {
  if (!condition) throw InvalidArgument(message);
}

}  // namespace hairgan
