#include "io/run_output_folder.h"

#include "io/atomic_file.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <random>
#include <stdexcept>

namespace plenoscene {

namespace fs = std::filesystem;

namespace {

constexpr const char* kLockName = ".plenoscene.lock";
constexpr const char* kEarlier = ".earlier";  // inside the staging folder: what publishing took away

int lockFolder(const fs::path& folder) {
  const std::string path = (folder / kLockName).string();
  const int fd = ::open(path.c_str(), O_CREAT | O_RDWR | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error(fmt::format("cannot lock {}: {}", path, std::strerror(errno)));
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int reason = errno;
    ::close(fd);
    throw std::runtime_error(reason == EWOULDBLOCK
                                 ? fmt::format("{}: another plenoscene run is writing into this folder (it holds {}); "
                                               "expected one writer per output folder",
                                               folder.string(), path)
                                 : fmt::format("cannot lock {}: {}", path, std::strerror(reason)));
  }
  return fd;
}

void move(const fs::path& from, const fs::path& to) {
  std::error_code error;
  fs::rename(from, to, error);
  if (error) throw std::runtime_error(fmt::format("cannot move {} to {}: {}", from.string(), to.string(), error.message()));
}

}  // namespace

RunOutputFolder::RunOutputFolder(const std::string& folder, std::vector<std::string> owned, std::string marker)
    : folder_(folder), marker_(std::move(marker)) {
  for (std::string& name : owned) {
    const bool isFolder = !name.empty() && name.back() == '/';
    if (isFolder) name.pop_back();
    owned_.push_back(name);
    ownedFolder_.push_back(isFolder);
  }
  std::error_code error;
  fs::create_directories(folder_, error);
  if (error) throw std::runtime_error(fmt::format("cannot create the folder {}: {}", folder, error.message()));
  for (std::size_t k = 0; k < owned_.size(); ++k) {
    const fs::file_status status = fs::symlink_status(folder_ / owned_[k]);
    if (!fs::exists(status)) continue;
    const bool kindMatches = ownedFolder_[k] ? fs::is_directory(status) : fs::is_regular_file(status);
    if (!kindMatches) {
      throw std::runtime_error(fmt::format("{}: this entry is in the way of the run's {} of that name; expected a {} "
                                           "or nothing there (move it away)",
                                           (folder_ / owned_[k]).string(), ownedFolder_[k] ? "folder" : "file",
                                           ownedFolder_[k] ? "folder" : "regular file"));
    }
  }
  lock_ = lockFolder(folder_);
  removeStaleTemporaries(folder);
  std::mt19937_64 random{std::random_device{}()};
  for (int attempt = 0;; ++attempt) {
    staging_ = folder_ / fmt::format(".plenoscene-run.tmp-{}-{:016x}", ::getpid(), random());
    if (fs::create_directory(staging_, error)) break;
    if (error || attempt == 15) {
      ::close(lock_);
      throw std::runtime_error(fmt::format("cannot create the staging folder {}: {}", staging_.string(),
                                           error ? error.message() : "it exists"));
    }
  }
}

RunOutputFolder::~RunOutputFolder() {
  std::error_code error;
  fs::remove_all(staging_, error);
  if (lock_ >= 0) ::close(lock_);
}

std::string RunOutputFolder::staged(const std::string& name) const { return (staging_ / name).string(); }

void RunOutputFolder::publish() {
  const std::string& marker = marker_;
  const fs::path earlier = staging_ / kEarlier;
  fs::create_directory(earlier);
  std::vector<std::string> names;  // the new entries, the marker last
  for (const fs::directory_entry& entry : fs::directory_iterator(staging_)) {
    const std::string name = entry.path().filename().string();
    if (name != kEarlier && name != marker) names.push_back(name);
  }
  std::sort(names.begin(), names.end());
  if (fs::exists(staging_ / marker)) names.push_back(marker);
  std::vector<std::string> takenAway, movedIn;
  std::vector<std::string> order{marker};  // the earlier marker goes first
  for (const std::string& name : owned_) {
    if (name != marker) order.push_back(name);
  }
  try {
    for (const std::string& name : order) {
      if (!fs::exists(fs::symlink_status(folder_ / name))) continue;
      move(folder_ / name, earlier / name);
      takenAway.push_back(name);
    }
    for (const std::string& name : names) {
      move(staging_ / name, folder_ / name);
      movedIn.push_back(name);
    }
  } catch (const std::exception&) {
    std::error_code ignored;  // put the folder back as it was, marker last
    for (auto n = movedIn.rbegin(); n != movedIn.rend(); ++n) fs::rename(folder_ / *n, staging_ / *n, ignored);
    for (auto n = takenAway.rbegin(); n != takenAway.rend(); ++n) fs::rename(earlier / *n, folder_ / *n, ignored);
    throw;
  }
}

}  // namespace plenoscene
