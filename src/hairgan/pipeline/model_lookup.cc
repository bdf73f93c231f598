#include "hairgan/pipeline/model_lookup.h"

#include <filesystem>

#include "hairgan/core/errors.h"
#include "hairgan/core/shipped_files.h"

namespace hairgan {

namespace fs = std::filesystem;

namespace {

constexpr const char* kDefaultModelName = "hairgan-cpu.pt";

}  // namespace

std::vector<std::string> DefaultModelCandidates() {
  return ShippedFileCandidates(std::string("models/") + kDefaultModelName, "HAIRGAN_MODEL");
}

std::string DefaultModelPath() {
  const std::vector<std::string> candidates = DefaultModelCandidates();
  const std::string found = FindShippedFile(candidates);
  if (!found.empty()) return found;
  return candidates.empty() ? std::string("models/") + kDefaultModelName : candidates.front();
}

net::LoadedGenerator LoadModelForReconstruction(const std::string& path) {
  if (!fs::is_regular_file(path)) {
    throw InvalidArgument("model file not found: " + path +
                          " (pass --model FILE, a generator written by `hairgan train`)");
  }
  return net::LoadGenerator(path);
}

}  // namespace hairgan
