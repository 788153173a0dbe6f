// SPDX-License-Identifier: MIT
#include "platform/install_location.h"

#include <filesystem>
#include <system_error>

namespace brdfbake {

namespace fs = std::filesystem;

std::string executable_path() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? "" : p.string();
}

std::string installed_data_directory(const std::string& executable) {
  if (executable.empty()) return "";
  const fs::path bin = fs::path(executable).parent_path();
  if (bin.filename() != "bin") return "";
  const fs::path data = bin.parent_path() / "share" / "brdfbake";
  std::error_code ec;
  return fs::is_directory(data, ec) ? data.string() : "";
}

}  // namespace brdfbake
