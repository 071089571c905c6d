#include "io/atomic_file.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace plenoscene {

AtomicFile::AtomicFile(std::string finalPath)
    : final_(std::move(finalPath)), temporary_(final_ + ".tmp-" + std::to_string(::getpid())) {}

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
    std::ofstream out(file.temporaryPath(), std::ios::binary);
    out << text;
    out.close();
    if (!out) throw std::runtime_error("cannot write " + file.temporaryPath());
  }
  file.commit();
}

}  // namespace plenoscene
