// Where the installed tool finds its data: beside the binary (BIN/../share/apfstar, as
// `cmake --install` lays it out), else the source tree it was built from.
#include <unistd.h>

#include <filesystem>

#include "cli.hpp"

namespace apfstar::cli {

std::string data_path(const std::string& relative) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path().parent_path() / APFSTAR_INSTALL_DATADIR / relative;
    if (fs::exists(installed, ec)) return installed.string();
  }
  return (fs::path(APFSTAR_SOURCE_DIR) / relative).string();
}

}  // namespace apfstar::cli
