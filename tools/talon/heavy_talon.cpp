#include "tools/talon/heavy_talon.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <system_error>

namespace talon::tools {

int ExecHeavyTalon(char** argv) {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::path self = fs::read_symlink("/proc/self/exe", error);
  const fs::path heavy = self.parent_path() / TALON_HEAVY_PATH;
  std::string reason;
  if (error) {
    reason = "cannot read /proc/self/exe: " + error.message();
  } else {
    execv(heavy.c_str(), argv);
    reason = std::strerror(errno);
  }
  std::cerr << "talon: error: cannot start " << heavy.string()
            << ", which runs every verb but check, dry-run, nodes and view: " << reason
            << " (it is built with talon: tools/build)\n";
  return 1;
}

}  // namespace talon::tools
