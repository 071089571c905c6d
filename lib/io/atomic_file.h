// Outputs are written under a temporary name in the same folder and renamed when
// complete, so an interrupted run never leaves a half-written file behind.
#pragma once

#include <string>

namespace plenoscene {

class AtomicFile {
 public:
  explicit AtomicFile(std::string finalPath);
  ~AtomicFile();  // removes the temporary file unless commit() succeeded
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  const std::string& temporaryPath() const { return temporary_; }
  void commit();  // renames the temporary file to the final path; throws on failure

 private:
  std::string final_;
  std::string temporary_;
  bool committed_ = false;
};

// Writes `text` to `path` through an AtomicFile.
void writeTextFileAtomically(const std::string& path, const std::string& text);

}  // namespace plenoscene
