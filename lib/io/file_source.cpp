#include "io/file_source.h"

#include "core/error.h"
#include "io/csv_table.h"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace plenoscene {

std::string DiskFiles::resolve(const std::string& name) const { return resolveScenePath(inputFile_, name); }

DiskFiles DiskFiles::inFolder(const std::string& folder) {
  return DiskFiles((std::filesystem::path(folder) / "input").string());  // a name in the folder; never read
}

std::string DiskFiles::text(const std::string& path, const std::string& kind) const { return readTextFile(path, kind); }

std::string MemoryFiles::text(const std::string& name, const std::string& kind) const {
  const auto found = texts_.find(name);
  if (found == texts_.end())
    throw InputError(fmt::format("{}: cannot open the {} file (not among the embedded files)", name, kind));
  return found->second;
}

std::string readTextFile(const std::string& path, const std::string& kind) {
  if (std::filesystem::is_directory(path)) {
    throw InputError(fmt::format("{}: is a directory; expected the {} file", path, kind));
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(fmt::format("{}: cannot open the {} file ({})", path, kind, std::strerror(errno)));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(fmt::format("{}: cannot read the {} file", path, kind));
  return text.str();
}

}  // namespace plenoscene
