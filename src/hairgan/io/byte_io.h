// Bounds-checked little-endian byte reading and writing for the binary strand formats (internal to
// the io layer).
//
// ByteReader walks a byte buffer; every read that would pass the end throws FormatError naming the
// file and the byte offset at which the missing value starts. The hosts hairgan supports are little
// endian, so values are copied with memcpy (checked at compile time below).
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "hairgan/core/errors.h"

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__,
              "hairgan's binary strand formats assume a little-endian host");

namespace hairgan::io_internal {

class ByteReader {
 public:
  ByteReader(const std::vector<uint8_t>& bytes, const std::string& path)
      : data_(bytes.data()), size_(bytes.size()), path_(path) {}

  size_t offset() const { return pos_; }
  size_t size() const { return size_; }
  size_t remaining() const { return size_ - pos_; }
  const std::string& path() const { return path_; }
  const uint8_t* data() const { return data_; }
  void Seek(size_t offset) { pos_ = offset; }

  // Throws FormatError at the current offset unless `n` more bytes follow; `what` names the value.
  void Need(uint64_t n, const std::string& what) const {
    if (n > remaining()) {
      throw FormatError(path_, static_cast<int64_t>(pos_),
                        "file ends after " + std::to_string(size_) + " bytes; " + what + " needs " +
                            std::to_string(n) + " bytes but only " + std::to_string(remaining()) +
                            " remain (truncated file or corrupt count)");
    }
  }

  template <typename T>
  T Read(const std::string& what) {
    Need(sizeof(T), what);
    T value;
    std::memcpy(&value, data_ + pos_, sizeof(T));
    pos_ += sizeof(T);
    return value;
  }

  // Copies `count` values of T (bounds already checked by the caller with Need, or checked here).
  template <typename T>
  void ReadArray(T* out, size_t count, const std::string& what) {
    Need(static_cast<uint64_t>(count) * sizeof(T), what);
    if (count > 0) std::memcpy(out, data_ + pos_, count * sizeof(T));
    pos_ += count * sizeof(T);
  }

  [[noreturn]] void Fail(size_t offset, const std::string& problem) const {
    throw FormatError(path_, static_cast<int64_t>(offset), problem);
  }

 private:
  const uint8_t* data_;
  size_t size_;
  const std::string& path_;
  size_t pos_ = 0;
};

// Appends the little-endian bytes of a value / array to a buffer.
template <typename T>
void Append(std::vector<uint8_t>* out, const T& value) {
  const size_t at = out->size();
  out->resize(at + sizeof(T));
  std::memcpy(out->data() + at, &value, sizeof(T));
}

template <typename T>
void AppendArray(std::vector<uint8_t>* out, const T* values, size_t count) {
  if (count == 0) return;
  const size_t at = out->size();
  out->resize(at + count * sizeof(T));
  std::memcpy(out->data() + at, values, count * sizeof(T));
}

// Index of the first non-finite value in values[0, count), or -1 when all are finite.
inline int64_t FirstNonFinite(const float* values, size_t count) {
  for (size_t i = 0; i < count; ++i) {
    if (!std::isfinite(values[i])) return static_cast<int64_t>(i);
  }
  return -1;
}

inline std::string DescribeFloat(float v) {
  if (std::isnan(v)) return "NaN";
  if (std::isinf(v)) return v > 0 ? "+Inf" : "-Inf";
  return std::to_string(v);
}

}  // namespace hairgan::io_internal
