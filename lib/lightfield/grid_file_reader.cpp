#include "lightfield/grid_file_reader.h"

#include "core/error.h"

#include <openvdb/io/GridDescriptor.h>

#include <filesystem>
#include <fstream>

namespace plenoscene {
namespace {

InputError truncated(const std::string& path) {
  return InputError(path + ": the light-field store is truncated or damaged (the file ends before its data)");
}

}  // namespace

// As io::Stream tags its input after the header: the file's versions and compression.
// `meta` must outlive the stream's use.
void GridFileReader::tagInput(std::istream& in, openvdb::io::StreamMetadata::Ptr& meta) const {
  openvdb::io::setStreamMetadataPtr(in, meta, /*transfer=*/false);
  openvdb::io::setVersion(in, libraryVersion(), fileVersion());
  openvdb::io::setDataCompression(in, compression());
}

GridFileReader::GridFileReader(const std::string& path) : path_(path) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) throw InputError(path + ": no such light-field store");
  bytes_ = std::filesystem::file_size(path, error);
  if (error) throw InputError(path + ": cannot read the light-field store: " + error.message());
  openvdb::initialize();
  std::ifstream in(path, std::ios::binary);
  std::int64_t magic = 0;
  if (!in.read(reinterpret_cast<char*>(&magic), sizeof magic) || magic != openvdb::OPENVDB_MAGIC) {
    throw InputError(path + ": not an OpenVDB file (it does not start with the VDB magic number)");
  }
  try {
    in.seekg(0);
    in.exceptions(std::ios::failbit | std::ios::badbit);
    readHeader(in);
    if (!inputHasGridOffsets()) {
      throw InputError(path + ": an OpenVDB file without grid offsets (written to a stream); a light-field store "
                              "is written with them, so that its grids can be read one at a time");
    }
    auto meta = std::make_shared<openvdb::io::StreamMetadata>();
    tagInput(in, meta);
    metadata_ = std::make_shared<openvdb::MetaMap>();
    metadata_->readMeta(in);
    const std::int32_t count = readGridCount(in);
    for (std::int32_t g = 0; g < count; ++g) {
      openvdb::io::GridDescriptor descriptor;
      descriptor.read(in);
      const auto end = static_cast<std::uintmax_t>(descriptor.getEndPos());
      if (descriptor.getEndPos() <= descriptor.getGridPos() || end > bytes_) throw truncated(path);
      const std::string name = descriptor.gridName();
      if (descriptor.isInstance()) {
        throw InputError(path + ": grid '" + name + "' shares the tree of another grid; a light-field store holds none");
      }
      names_.push_back(name);
      descriptors_.emplace(name, descriptor);
      descriptor.seekToEnd(in);
    }
  } catch (const InputError&) {
    throw;
  } catch (const std::ios_base::failure&) {
    throw truncated(path);
  } catch (const std::exception& e) {
    throw InputError(path + ": cannot read the light-field store: " + e.what());
  }
}

openvdb::GridBase::Ptr GridFileReader::read(const std::string& name) const {
  const auto it = descriptors_.find(name);
  if (it == descriptors_.end()) throw InputError(path_ + ": grid '" + name + "' is missing");
  const openvdb::io::GridDescriptor& descriptor = it->second;
  try {
    openvdb::GridBase::Ptr grid = openvdb::GridBase::createGrid(descriptor.gridType());
    grid->setSaveFloatAsHalf(descriptor.saveFloatAsHalf());
    std::ifstream in(path_, std::ios::binary);
    if (!in) throw InputError(path_ + ": cannot open the light-field store for reading");
    in.exceptions(std::ios::failbit | std::ios::badbit);
    auto meta = std::make_shared<openvdb::io::StreamMetadata>();
    tagInput(in, meta);
    descriptor.seekToGrid(in);
    readGrid(grid, descriptor, in);
    return grid;
  } catch (const InputError&) {
    throw;
  } catch (const std::ios_base::failure&) {
    throw truncated(path_);
  } catch (const std::exception& e) {
    throw InputError(path_ + ": cannot read grid '" + name + "': " + e.what());
  }
}

}  // namespace plenoscene
