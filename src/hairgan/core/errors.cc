#include "hairgan/core/errors.h"

namespace hairgan {

namespace {
std::string FormatMessage(const std::string& path, int64_t offset, const std::string& problem) {
  if (offset < 0) return path + ": " + problem;
  return path + ": byte " + std::to_string(offset) + ": " + problem;
}
}  // namespace

FormatError::FormatError(const std::string& path, int64_t offset, const std::string& problem)
    : Error(FormatMessage(path, offset, problem)), path_(path), offset_(offset) {}

}  // namespace hairgan
