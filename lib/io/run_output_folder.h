// The files of one run, published into an output folder as one set.
//
// Everything is written into a staging folder inside the output folder and moved into place
// once the run has succeeded; the output folder is locked against a second writer for the
// whole run. Publishing first takes away the set's marker (report.json), then every entry an
// earlier run of the same kind left there, then moves in the new entries and the marker last:
// wherever a run stops, a marker in the folder stands beside the files of its own run only,
// and a failed run publishes nothing. Files of the user's that the run does not own are left
// alone.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace plenoscene {

class RunOutputFolder {
 public:
  // `owned`: every entry a run of this kind writes, folders with a trailing '/'
  // ("previews/"); those this run does not write are taken away when it publishes.
  // `marker`: the file moved in last (report.json).
  // Creates `folder` if needed, locks it (std::runtime_error naming the folder when another
  // process holds the lock), checks that no owned name is taken by an entry of the other
  // kind (a folder where the run writes a file: never replaced), removes the temporaries of
  // dead processes, and creates the staging folder.
  RunOutputFolder(const std::string& folder, std::vector<std::string> owned, std::string marker);
  ~RunOutputFolder();  // removes the staging folder and what it holds; releases the lock
  RunOutputFolder(const RunOutputFolder&) = delete;
  RunOutputFolder& operator=(const RunOutputFolder&) = delete;

  // Where to write the entry (file or folder) `name` of the set.
  std::string staged(const std::string& name) const;

  // Publishes the staged entries. If a move fails, the folder is put back as it was and
  // std::runtime_error names the entry.
  void publish();

 private:
  std::filesystem::path folder_;
  std::vector<std::string> owned_;  // names, without the folders' '/'
  std::vector<bool> ownedFolder_;
  std::string marker_;
  std::filesystem::path staging_;
  int lock_ = -1;  // file descriptor holding flock(LOCK_EX) on <folder>/.plenoscene.lock
};

}  // namespace plenoscene
