// The files an input names, read by the names the input gives them: from disk, relative to
// the input file's folder (a scene file), or from texts held in memory (the atmosphere a
// light-field store carries, atmosphere/embedded_atmosphere.h). A reader that reads every
// file through a FileSource serves both, with the same parsing and so the same results.
#pragma once

#include <map>
#include <string>

namespace plenoscene {

class FileSource {
 public:
  virtual ~FileSource() = default;
  // The name `name` (as the input gives it) is read under and reported as in messages.
  virtual std::string resolve(const std::string& name) const = 0;
  // The text of a resolved name; InputError "<name>: cannot open the <kind> file (...)" when
  // there is none. `kind` says what the file holds ("CSV", "uvspec output").
  virtual std::string text(const std::string& resolved, const std::string& kind) const = 0;
};

// Files on disk: relative names resolve against the folder of `inputFile`.
class DiskFiles final : public FileSource {
 public:
  explicit DiskFiles(std::string inputFile) : inputFile_(std::move(inputFile)) {}
  // Relative names resolve against `folder` itself.
  static DiskFiles inFolder(const std::string& folder);
  std::string resolve(const std::string& name) const override;
  std::string text(const std::string& path, const std::string& kind) const override;

 private:
  std::string inputFile_;
};

// Texts by name; a name resolves to itself.
class MemoryFiles final : public FileSource {
 public:
  explicit MemoryFiles(std::map<std::string, std::string> texts) : texts_(std::move(texts)) {}
  std::string resolve(const std::string& name) const override { return name; }
  std::string text(const std::string& name, const std::string& kind) const override;

 private:
  std::map<std::string, std::string> texts_;
};

// The bytes of a file; InputError "<path>: cannot open the <kind> file (<reason>)".
std::string readTextFile(const std::string& path, const std::string& kind);

}  // namespace plenoscene
