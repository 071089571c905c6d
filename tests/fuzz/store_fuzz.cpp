// Fuzz target: opening a light-field store, structure-aware. OpenVDB's own header parser
// allocates the lengths a file declares before reading them (under AddressSanitizer a forged
// length aborts), so the fuzzer does not forge bytes: it edits a valid store through OpenVDB
// (metadata values and types, grids removed or renamed, coefficients set to any float bits)
// and opens the result. The store must then open with finite lobes or give an InputError;
// anything else is a finding.
#include "core/error.h"
#include "lightfield/lightfield_file.h"
#include "lightfield/lightfield_store.h"
#include "lightfield/lobe_basis.h"

#include <fuzzer/FuzzedDataProvider.h>
#include <unistd.h>

#ifndef OPENVDB_USE_DELAYED_LOADING  // as the library is built (LeafBuffer's layout)
#define OPENVDB_USE_DELAYED_LOADING
#endif
#include <openvdb/openvdb.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

namespace {

const std::string kDirectory = "/tmp/plenoscene_fuzz_" + std::to_string(::getpid());

// A store of 4 wavelengths kept in a spectral basis of 2 spectra, SH order 1, and 27 voxels
// of known values, written once.
const std::string& validStore() {
  static const std::string path = [] {
    plenoscene::VoxelLobes lobes;
    const auto basis = plenoscene::makeLobeBasis("sh", 1);
    lobes.voxelSize_m = 0.5;
    lobes.channels = 4;
    lobes.coefficients = basis->size();
    for (int i = 0; i < 27; ++i) lobes.voxels.push_back({i % 3, (i / 3) % 3, i / 9});
    lobes.radiance.assign(lobes.voxels.size() * lobes.channels * lobes.coefficients, 0.1f);
    lobes.area.assign(lobes.voxels.size() * lobes.coefficients, 0.2f);
    lobes.surfaceArea.assign(lobes.voxels.size(), 0.25f);
    plenoscene::StoreDescription d;
    d.grid = plenoscene::SpectralGrid::fromList({450, 550, 650, 750});
    d.spectral = {4, 2, {0.5f, 0.5f, 0.5f, 0.5f, 0.5f, -0.5f, 0.5f, -0.5f}};  // orthonormal
    d.spectralTolerance = 1e-3;
    d.basis = basis->name();
    d.order = basis->order();
    d.atmosphere = "fuzz";
    d.settings = {{"scene", "fuzz.json"}};
    const std::string file = kDirectory + "_valid.vdb";
    plenoscene::writeLightField(file, lobes, d);
    return file;
  }();
  return path;
}

void editMetadata(FuzzedDataProvider& in, openvdb::MetaMap& meta) {
  std::vector<std::string> keys;
  for (auto it = meta.beginMeta(); it != meta.endMeta(); ++it) keys.push_back(it->first);
  if (keys.empty()) return;
  const std::string key = keys[in.ConsumeIntegralInRange<std::size_t>(0, keys.size() - 1)];
  meta.removeMeta(key);
  switch (in.ConsumeIntegralInRange(0, 3)) {
    case 0: meta.insertMeta(key, openvdb::DoubleMetadata(in.ConsumeFloatingPoint<double>())); break;
    case 1: meta.insertMeta(key, openvdb::Int32Metadata(in.ConsumeIntegral<std::int32_t>())); break;
    case 2: meta.insertMeta(key, openvdb::StringMetadata(in.ConsumeRandomLengthString(64))); break;
    default: break;  // removed
  }
}

void editGrids(FuzzedDataProvider& in, openvdb::GridPtrVec& grids) {
  openvdb::GridBase::Ptr& grid = grids[in.ConsumeIntegralInRange<std::size_t>(0, grids.size() - 1)];
  switch (in.ConsumeIntegralInRange(0, 2)) {
    case 0: {  // one coefficient set to any float, NaN and infinities included
      const auto floats = openvdb::gridPtrCast<openvdb::FloatGrid>(grid);
      if (!floats) break;
      auto value = floats->tree().beginValueOn();
      for (int skip = in.ConsumeIntegralInRange(0, 26); value && skip > 0; --skip) ++value;
      if (value) value.setValue(in.ConsumeFloatingPoint<float>());
      break;
    }
    case 1: grid->setName(in.ConsumeRandomLengthString(16)); break;
    default: grids.erase(grids.begin() + (&grid - grids.data())); break;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  openvdb::initialize();
  FuzzedDataProvider in(data, size);
  openvdb::io::File original(validStore());
  original.open(false);
  openvdb::GridPtrVec grids = *original.getGrids();
  openvdb::MetaMap::Ptr meta = original.getMetadata();
  original.close();
  for (int edits = in.ConsumeIntegralInRange(1, 4); edits > 0 && in.remaining_bytes() > 0 && !grids.empty(); --edits) {
    if (in.ConsumeBool()) editMetadata(in, *meta);
    else editGrids(in, grids);
  }
  const std::string edited = kDirectory + "_edited.vdb";
  openvdb::io::File(edited).write(grids, *meta);
  try {
    const plenoscene::LightFieldStore store = plenoscene::LightFieldStore::open(edited);
    const plenoscene::VoxelLobes& lobes = store.lobes();
    for (float v : lobes.radiance) {
      if (!std::isfinite(v)) std::abort();
    }
    if (!(store.voxelSize_m() > 0) || !std::isfinite(store.voxelSize_m())) std::abort();
  } catch (const plenoscene::InputError&) {
  }
  return 0;
}
