// The study's sweep of the store's surface (radiance sheets) against the sheet tolerance,
// at the scene's voxel size and sheet order: sheets per voxel, the surface's bytes in
// lightfield.vdb, the time to build them, and a query at the surface (StoredSurface)
// against formula (13) on the mesh pixel by pixel (study/pixel_agreement.h) for a nadir
// and a 30° orthographic view whose pixels are half the median facet edge.
#pragma once

#include "study/study_context.h"
#include "study/study_section.h"

namespace plenoscene {

struct SheetViewResult {
  double within1 = 0, within5 = 0;  // shares of the pixels
  double p99 = 0, largest = 0;      // relative differences; PixelAgreement::kUnmatched where only one sees a surface
};

struct SheetRow {
  double tolerance = 0;
  std::size_t sheets = 0;
  double sheetsPerVoxel = 0;
  double surfaceBytes = 0;  // lightfield.vdb with the surface less without it
  double buildSeconds = 0;
  SheetViewResult nadir, oblique;
};

struct SheetSweep {
  std::string channels;
  double voxelSize_m = 0, pixel_m = 0;
  int order = 0;
  std::size_t triangles = 0;
  std::vector<SheetRow> rows;

  StudySection section() const;
};

SheetSweep runSheetSweep(const StudyContext& context);

}  // namespace plenoscene
