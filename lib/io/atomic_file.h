// Outputs are written under a temporary name in the same folder and renamed when
// complete, so an interrupted run never leaves a half-written file behind.
//
// The temporary, <final>.tmp-<pid>-<random>, is created with O_CREAT | O_EXCL | O_NOFOLLOW:
// a file or symbolic link already at that name (planted, or left by a dead process) is never
// opened, let alone followed; its name carries the writer's process id so that
// removeStaleTemporaries() can tell a dead writer's leftovers from a live one's.
#pragma once

#include <stdexcept>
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

// "cannot write <path>: <the reason errno gives>" (No space left on device, ...), for a
// write that has just failed.
std::runtime_error writeFailure(const std::string& path);

// Removes from `folder` the temporaries (AtomicFile's and StagingFolder's) of processes that
// no longer run; a live process's are left alone.
void removeStaleTemporaries(const std::string& folder);

}  // namespace plenoscene
