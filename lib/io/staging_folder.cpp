#include "io/staging_folder.h"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <random>
#include <stdexcept>

namespace plenoscene {

namespace fs = std::filesystem;

StagingFolder::StagingFolder(const std::string& finalPath) {
  const fs::path path(finalPath);
  finalFolder_ = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  fileName_ = path.filename();
  // .<name>.tmp-<pid>-<random>: created only if nothing is at that name (removeStaleTemporaries
  // recognises it).
  std::mt19937_64 random{std::random_device{}()};
  for (int attempt = 0;; ++attempt) {
    staging_ = finalFolder_ / fmt::format(".{}.tmp-{}-{:016x}", fileName_.string(), ::getpid(), random());
    std::error_code error;
    if (fs::create_directory(staging_, error)) break;
    if (error || attempt == 15) {
      throw std::runtime_error("cannot write " + finalPath + ": cannot create the folder " + staging_.string() + ": " +
                               (error ? error.message() : "it exists"));
    }
  }
}

StagingFolder::~StagingFolder() {
  std::error_code error;
  fs::remove_all(staging_, error);
}

std::string StagingFolder::stagedPath() const { return (staging_ / fileName_).string(); }

void StagingFolder::commit(const std::vector<std::string>& last) {
  std::vector<fs::path> names;
  for (const fs::directory_entry& entry : fs::directory_iterator(staging_)) names.push_back(entry.path().filename());
  const auto isLast = [&last](const fs::path& name) {
    return std::find(last.begin(), last.end(), name.string()) != last.end();
  };
  std::stable_partition(names.begin(), names.end(), [&isLast](const fs::path& name) { return !isLast(name); });
  std::vector<fs::path> moved;
  for (const fs::path& name : names) {
    std::error_code error;
    fs::rename(staging_ / name, finalFolder_ / name, error);
    if (error) {
      const std::string reason = error.message();
      for (const fs::path& done : moved) fs::remove(done, error);
      throw std::runtime_error("cannot move " + (staging_ / name).string() + " to " + (finalFolder_ / name).string() +
                               ": " + reason);
    }
    moved.push_back(finalFolder_ / name);
  }
}

}  // namespace plenoscene
