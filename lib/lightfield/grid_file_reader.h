// The grids of an OpenVDB file read one at a time by name, as io::File reads them, but
// through streams that throw at a short read: io::File goes on after one and then trusts
// garbage lengths (a file cut inside its metadata made it allocate gigabytes). Opening
// reads the header, the file metadata and every grid's descriptor (name, type, offsets),
// checking that each grid ends within the file; a grid is read only when asked for, so
// a query reads the grids it needs and nothing else. Reading is thread-safe: each call
// reads through its own stream.
#pragma once

#include <openvdb/openvdb.h>

#include <cstdint>
#include <istream>
#include <map>
#include <string>
#include <vector>

namespace plenoscene {

class GridFileReader : public openvdb::io::Archive {
 public:
  // InputError naming the file for a missing file, a file that is not OpenVDB, or one
  // that ends before its descriptors say.
  explicit GridFileReader(const std::string& path);

  const openvdb::MetaMap& metadata() const { return *metadata_; }
  std::vector<std::string> names() const { return names_; }  // in file order
  bool has(const std::string& name) const { return descriptors_.count(name) > 0; }
  // The grid `name` (InputError if the file has none), read in full.
  openvdb::GridBase::Ptr read(const std::string& name) const;

 private:
  void tagInput(std::istream& in, openvdb::io::StreamMetadata::Ptr& meta) const;
  std::string path_;
  std::uintmax_t bytes_ = 0;
  openvdb::MetaMap::Ptr metadata_;
  std::vector<std::string> names_;
  std::map<std::string, openvdb::io::GridDescriptor> descriptors_;
};

}  // namespace plenoscene
