#include "io/atomic_file.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>

namespace plenoscene {
namespace {

// <final>.tmp-<pid>-<16 hex digits>, created exclusively; retried on the (unlikely) clash.
std::string createTemporary(const std::string& finalPath) {
  static thread_local std::mt19937_64 random{std::random_device{}()};
  for (int attempt = 0; attempt < 16; ++attempt) {
    char suffix[17];
    std::snprintf(suffix, sizeof suffix, "%016llx", static_cast<unsigned long long>(random()));
    const std::string path = finalPath + ".tmp-" + std::to_string(::getpid()) + "-" + suffix;
    const int fd = ::open(path.c_str(), O_CREAT | O_EXCL | O_WRONLY | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd >= 0) {
      ::close(fd);
      return path;
    }
    if (errno != EEXIST) throw writeFailure(path);
  }
  throw std::runtime_error("cannot write " + finalPath + ": no free temporary name beside it");
}

bool processRuns(long pid) { return pid > 0 && (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM); }

}  // namespace

AtomicFile::AtomicFile(std::string finalPath) : final_(std::move(finalPath)), temporary_(createTemporary(final_)) {}

AtomicFile::~AtomicFile() {
  if (!committed_) std::remove(temporary_.c_str());
}

void AtomicFile::commit() {
  std::error_code error;
  std::filesystem::rename(temporary_, final_, error);
  if (error) throw std::runtime_error("cannot rename " + temporary_ + " to " + final_ + ": " + error.message());
  committed_ = true;
}

void writeTextFileAtomically(const std::string& path, const std::string& text) {
  AtomicFile file(path);
  {
    std::ofstream out(file.temporaryPath(), std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) throw writeFailure(file.temporaryPath());
    out.close();
    if (!out) throw writeFailure(file.temporaryPath());
  }
  file.commit();
}

std::runtime_error writeFailure(const std::string& path) {
  const int reason = errno;
  return std::runtime_error("cannot write " + path + ": " +
                            (reason ? std::strerror(reason) : "the write failed (no reason given by the system)"));
}

void removeStaleTemporaries(const std::string& folder) {
  static const std::regex temporary(R"(.*\.tmp-([0-9]+)-[0-9a-f]{16})");  // only names these classes make
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(folder, error)) {
    std::smatch match;
    const std::string name = entry.path().filename().string();
    if (!std::regex_match(name, match, temporary) || processRuns(std::stol(match[1].str()))) continue;
    std::filesystem::remove_all(entry.path(), error);
  }
}

}  // namespace plenoscene
