#include "lightfield/sheet_grids.h"

#include "core/error.h"

#include <fmt/format.h>
#include <openvdb/points/PointAttribute.h>
#include <openvdb/points/PointConversion.h>

#include <algorithm>
#include <cmath>

namespace plenoscene {
namespace {

using openvdb::points::PointDataGrid;
namespace points = openvdb::points;

// A point grid of one point per position; positions must lie in the voxels meant for them.
struct PointGrid {
  openvdb::math::Transform::Ptr transform;
  openvdb::tools::PointIndexGrid::Ptr index;
  PointDataGrid::Ptr grid;

  PointGrid(const std::vector<openvdb::Vec3R>& positions, double voxelSize_m)
      : transform(openvdb::math::Transform::createLinearTransform(voxelSize_m)) {
    const points::PointAttributeVector<openvdb::Vec3R> wrapper(positions);
    index = openvdb::tools::createPointIndexGrid<openvdb::tools::PointIndexGrid>(wrapper, *transform);
    grid = points::createPointDataGrid<points::NullCodec, PointDataGrid>(*index, wrapper, *transform);
  }

  template <class T>
  void add(const std::string& name, const std::vector<T>& values, openvdb::Index stride = 1) {
    points::appendAttribute<T>(grid->tree(), name, T(), stride);
    points::populateAttribute(grid->tree(), index->tree(), name, points::PointAttributeVector<T>(values, stride),
                              stride);
  }
};

openvdb::Vec3f vdb(const Vec3f& v) { return {v.x, v.y, v.z}; }

// The sheet's centroid, held inside its voxel (float rounding may put it on a face).
openvdb::Vec3R insideVoxel(const Vec3f& centroid, const std::array<std::int32_t, 3>& voxel, double h) {
  openvdb::Vec3R p;
  for (int a = 0; a < 3; ++a) {
    const double centre = voxel[a] * h;
    p[a] = std::clamp(double(centroid[a]), centre - 0.499 * h, centre + 0.499 * h);
  }
  return p;
}

template <class T>
points::AttributeHandle<T> handle(const PointDataGrid::TreeType::LeafNodeType& leaf, const std::string& name,
                                  openvdb::Index stride, const std::string& grid, const std::string& path) {
  const std::size_t pos = leaf.attributeSet().find(name);
  if (pos == points::AttributeSet::INVALID_POS) {
    throw InputError(fmt::format("{}: grid '{}' has no attribute '{}'", path, grid, name));
  }
  const points::AttributeArray& array = leaf.constAttributeArray(pos);
  if (!array.hasValueType<T>() || array.stride() != stride) {
    throw InputError(fmt::format("{}: attribute '{}' of grid '{}' is not of {} values with stride {}", path, name, grid,
                                 openvdb::typeNameAsString<T>(), stride));
  }
  return points::AttributeHandle<T>(array);
}

void requireFinite(double value, const std::string& what, const std::string& path) {
  if (!std::isfinite(value)) throw InputError(fmt::format("{}: {} is not finite", path, what));
}

}  // namespace

PointDataGrid::Ptr sheetGrid(const SurfaceSheets& s, double h, bool halfFloats, const SpectralBasis& spectral) {
  std::vector<openvdb::Vec3R> positions;
  std::vector<std::int32_t> id, material;
  std::vector<openvdb::Vec3f> normal;
  for (std::size_t i = 0; i < s.size(); ++i) {
    positions.push_back(insideVoxel(s.centroid_m[i], s.voxel[i], h));
    id.push_back(static_cast<std::int32_t>(i));
    material.push_back(static_cast<std::int32_t>(s.material[i]));
    normal.push_back(vdb(s.normal[i]));
  }
  PointGrid g(positions, h);
  g.add("id", id);
  g.add("area", s.area_m2);
  g.add("normal", normal);
  g.add("material", material);
  g.add("lit_fraction", s.litFraction);
  const std::size_t N = s.coefficients, R = spectral.rank, rows = R > 0 ? R : s.channels;
  const auto stride = static_cast<openvdb::Index>(rows * N);
  std::vector<float> weights;
  if (R > 0) {
    weights.resize(s.size() * R * N);
    for (std::size_t i = 0; i < s.size(); ++i) spectral.project(s.diffuseLobe(i, 0), N, &weights[i * R * N]);
  }
  const std::vector<float>& diffuse = R > 0 ? weights : s.diffuse;
  if (halfFloats) {
    points::appendAttribute(g.grid->tree(), "diffuse",
                            points::TypedAttributeArray<float, points::TruncateCodec>::attributeType(), stride);
    points::populateAttribute(g.grid->tree(), g.index->tree(), "diffuse",
                              points::PointAttributeVector<float>(diffuse, stride), stride);
  } else {
    g.add("diffuse", diffuse, stride);
  }
  g.grid->setName(kSheetGridName);
  g.grid->insertMeta("content", openvdb::StringMetadata("radiance sheets: lit fraction and diffuse lobes"));
  g.grid->insertMeta("unit", openvdb::StringMetadata("area m2; diffuse W m-2 sr-1 nm-1"));
  return g.grid;
}

PointDataGrid::Ptr triangleGrid(const SurfaceSheets& s, double h) {
  std::vector<openvdb::Vec3R> positions;
  std::vector<openvdb::Vec3f> corner[3];
  std::vector<std::int32_t> sheet;
  for (std::size_t t = 0; t < s.triangles.size(); ++t) {
    const auto& v = s.triangles[t];
    const Vec3d c = (toDouble(v[0]) + toDouble(v[1]) + toDouble(v[2])) / 3.0;
    positions.emplace_back(c.x, c.y, c.z);
    for (int k = 0; k < 3; ++k) corner[k].push_back(vdb(v[k]));
    sheet.push_back(static_cast<std::int32_t>(s.sheetOfTriangle[t]));
  }
  PointGrid g(positions, h);
  for (int k = 0; k < 3; ++k) g.add(fmt::format("v{}", k), corner[k]);
  g.add("sheet", sheet);
  g.grid->setName(kTriangleGridName);
  g.grid->insertMeta("content", openvdb::StringMetadata("mesh triangles: corners v0 v1 v2 and the sheet of each"));
  g.grid->insertMeta("unit", openvdb::StringMetadata("m"));
  return g.grid;
}

SurfaceSheets readSheetGrids(const PointDataGrid& sheetPoints, const PointDataGrid& trianglePoints,
                             const SheetChannels& channels, int order, double tolerance, const std::string& path) {
  SurfaceSheets s;
  s.channels = channels.kept.size();
  s.order = order;
  s.coefficients = static_cast<std::size_t>((order + 1) * (order + 1));
  s.tolerance = tolerance;
  const std::size_t S = points::pointCount(sheetPoints.tree());
  const std::size_t N = s.coefficients, K = s.channels;
  const SpectralBasis* spectral = channels.spectral && channels.spectral->rank > 0 ? channels.spectral : nullptr;
  const auto stride = static_cast<openvdb::Index>((spectral ? spectral->rank : channels.inFile) * N);
  std::vector<float> stored(stride);
  s.voxel.resize(S);
  s.centroid_m.resize(S);
  s.normal.resize(S);
  s.area_m2.resize(S);
  s.material.resize(S);
  s.litFraction.resize(S);
  s.diffuse.resize(S * K * N);
  std::vector<char> seen(S, 0);
  const openvdb::math::Transform& transform = sheetPoints.transform();
  for (auto leaf = sheetPoints.tree().cbeginLeaf(); leaf; ++leaf) {
    const auto P = handle<openvdb::Vec3f>(*leaf, "P", 1, kSheetGridName, path);
    const auto id = handle<std::int32_t>(*leaf, "id", 1, kSheetGridName, path);
    const auto area = handle<float>(*leaf, "area", 1, kSheetGridName, path);
    const auto normal = handle<openvdb::Vec3f>(*leaf, "normal", 1, kSheetGridName, path);
    const auto material = handle<std::int32_t>(*leaf, "material", 1, kSheetGridName, path);
    const auto lit = handle<float>(*leaf, "lit_fraction", 1, kSheetGridName, path);
    const auto diffuse = handle<float>(*leaf, "diffuse", stride, kSheetGridName, path);
    for (auto index = leaf->beginIndexOn(); index; ++index) {
      const std::int32_t i = id.get(*index);
      if (i < 0 || std::size_t(i) >= S || seen[i]) {
        throw InputError(fmt::format("{}: grid '{}' holds sheet id {}; expected each of 0 … {} once", path,
                                     kSheetGridName, i, S - 1));
      }
      seen[i] = 1;
      const openvdb::Coord ijk = index.getCoord();
      s.voxel[i] = {ijk.x(), ijk.y(), ijk.z()};
      const openvdb::Vec3d p = transform.indexToWorld(P.get(*index) + ijk.asVec3d());
      s.centroid_m[i] = Vec3f(float(p.x()), float(p.y()), float(p.z()));
      const openvdb::Vec3f n = normal.get(*index);
      s.normal[i] = Vec3f(n.x(), n.y(), n.z());
      s.area_m2[i] = area.get(*index);
      if (material.get(*index) < 0) {
        throw InputError(fmt::format("{}: sheet {} of grid '{}' has material {}; expected an index >= 0", path, i,
                                     kSheetGridName, material.get(*index)));
      }
      s.material[i] = static_cast<std::uint32_t>(material.get(*index));
      s.litFraction[i] = lit.get(*index);
      const std::string what = fmt::format("sheet {} of grid '{}'", i, kSheetGridName);
      requireFinite(s.area_m2[i] + s.litFraction[i] + n.x() + n.y() + n.z(), what, path);
      for (openvdb::Index k = 0; k < stride; ++k) {
        stored[k] = diffuse.get(*index, k);
        requireFinite(stored[k], what + "'s diffuse lobe", path);
      }
      float* lobes = &s.diffuse[std::size_t(i) * K * N];
      if (spectral) {
        spectral->reconstruct(stored.data(), N, channels.kept, lobes);
      } else {
        for (std::size_t c = 0; c < K; ++c) std::copy_n(&stored[channels.kept[c] * N], N, &lobes[c * N]);
      }
      for (std::size_t k = 0; k < K * N; ++k) requireFinite(lobes[k], what + "'s diffuse lobe, rebuilt", path);
    }
  }
  const auto missing = std::find(seen.begin(), seen.end(), 0);
  if (missing != seen.end()) {
    throw InputError(fmt::format("{}: grid '{}' holds no sheet of id {}; expected each of 0 … {} once", path,
                                 kSheetGridName, missing - seen.begin(), S - 1));
  }
  for (auto leaf = trianglePoints.tree().cbeginLeaf(); leaf; ++leaf) {
    const points::AttributeHandle<openvdb::Vec3f> corner[3] = {
        handle<openvdb::Vec3f>(*leaf, "v0", 1, kTriangleGridName, path),
        handle<openvdb::Vec3f>(*leaf, "v1", 1, kTriangleGridName, path),
        handle<openvdb::Vec3f>(*leaf, "v2", 1, kTriangleGridName, path)};
    const auto sheet = handle<std::int32_t>(*leaf, "sheet", 1, kTriangleGridName, path);
    for (auto index = leaf->beginIndexOn(); index; ++index) {
      const std::int32_t i = sheet.get(*index);
      if (i < 0 || std::size_t(i) >= S) {
        throw InputError(fmt::format("{}: a triangle of grid '{}' names sheet {}; the store holds {} sheets", path,
                                     kTriangleGridName, i, S));
      }
      std::array<Vec3f, 3> t;
      for (int k = 0; k < 3; ++k) {
        const openvdb::Vec3f v = corner[k].get(*index);
        requireFinite(v.x() + v.y() + v.z(), fmt::format("a corner of a triangle of grid '{}'", kTriangleGridName),
                      path);
        t[k] = Vec3f(v.x(), v.y(), v.z());
      }
      s.triangles.push_back(t);
      s.sheetOfTriangle.push_back(static_cast<std::uint32_t>(i));
    }
  }
  return s;
}

}  // namespace plenoscene
