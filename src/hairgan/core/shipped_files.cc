#include "hairgan/core/shipped_files.h"

#include <cstdlib>
#include <filesystem>

#ifndef HAIRGAN_SOURCE_DIR
#define HAIRGAN_SOURCE_DIR ""
#endif
#ifndef HAIRGAN_INSTALL_DATADIR
#define HAIRGAN_INSTALL_DATADIR ""
#endif

namespace hairgan {

namespace fs = std::filesystem;

std::string ExecutableFolder() {
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  return error ? std::string() : exe.parent_path().string();
}

std::vector<std::string> ShippedFileCandidates(const std::string& relative,
                                               const std::string& env_var) {
  std::vector<std::string> out;
  if (!env_var.empty()) {
    if (const char* env = std::getenv(env_var.c_str()); env && *env) out.push_back(env);
  }
  const auto add = [&](const fs::path& root) {
    out.push_back((root / relative).lexically_normal().string());
  };
  const std::string exe = ExecutableFolder();
  if (!exe.empty()) add(fs::path(exe).parent_path());
  if (*HAIRGAN_SOURCE_DIR) add(HAIRGAN_SOURCE_DIR);
  if (*HAIRGAN_INSTALL_DATADIR) add(fs::path(HAIRGAN_INSTALL_DATADIR) / "hairgan");
  return out;
}

std::string FindShippedFile(const std::vector<std::string>& candidates) {
  for (const std::string& c : candidates)
    if (fs::is_regular_file(c)) return c;
  return "";
}

}  // namespace hairgan
