// Outputs that a library writes as several files under names it derives itself (GDAL's
// ENVI driver: x.img, x.hdr, x.img.msk) are written into a hidden folder beside the final
// path and moved into place once complete, so that an interrupted or failed write leaves
// no half-written file behind (the multi-file counterpart of AtomicFile).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace plenoscene {

class StagingFolder {
 public:
  // Creates <folder of finalPath>/.<file name>.tmp-<pid>-<random>; throws std::runtime_error naming
  // finalPath when the folder cannot be created.
  explicit StagingFolder(const std::string& finalPath);
  ~StagingFolder();  // removes the staging folder and anything still in it
  StagingFolder(const StagingFolder&) = delete;
  StagingFolder& operator=(const StagingFolder&) = delete;

  // Where to write the file that will become finalPath (same file name, in the staging folder).
  std::string stagedPath() const;

  // Moves every file of the staging folder into the final folder under the same name, the
  // names listed in `last` after all others (the header last, so a reader that finds it
  // finds the data). If a move fails, the files already moved are removed and
  // std::runtime_error names the file.
  void commit(const std::vector<std::string>& last = {});

 private:
  std::filesystem::path finalFolder_;
  std::filesystem::path fileName_;
  std::filesystem::path staging_;
};

}  // namespace plenoscene
