#include "scene/primitives.h"

#include "core/error.h"
#include "core/memory_budget.h"
#include "core/units.h"
#include "scene/facet_table.h"
#include "scene/geometry_types.h"

#include <fmt/format.h>

#include <cmath>

namespace plenoscene {
namespace {

// The divisor d of n whose ratio (n / d) / d is closest to `aspect`.
long divisorClosestToAspect(long n, double aspect) {
  long best = 1;
  double bestMiss = INFINITY;
  for (long d = 1; d <= n; ++d) {
    if (n % d != 0) continue;
    const double miss = std::abs(std::log((static_cast<double>(n) / d) / d / aspect));
    if (miss < bestMiss) {
      bestMiss = miss;
      best = d;
    }
  }
  return best;
}

}  // namespace

TriangleMesh makeRectangle(double size_x, double size_y, long facetCount, std::uint32_t material) {
  if (facetCount < 2 || facetCount % 2 != 0) {
    throw InputError(
        fmt::format("a rectangle needs an even facet count >= 2 (two triangles per cell), got {}", facetCount));
  }
  if (!(size_x > 0) || !(size_y > 0)) {
    throw InputError(fmt::format("a rectangle needs positive sizes, got {} × {} m", size_x, size_y));
  }
  const long cells = facetCount / 2;
  const long ny = divisorClosestToAspect(cells, size_x / size_y);
  const long nx = cells / ny;
  TriangleMesh mesh;
  for (long j = 0; j <= ny; ++j) {
    for (long i = 0; i <= nx; ++i) {
      mesh.vertices.emplace_back(size_x * (static_cast<double>(i) / nx - 0.5),
                                 size_y * (static_cast<double>(j) / ny - 0.5), 0.0);
    }
  }
  const auto vertex = [&](long i, long j) { return static_cast<std::uint32_t>(j * (nx + 1) + i); };
  for (long j = 0; j < ny; ++j) {
    for (long i = 0; i < nx; ++i) {
      mesh.triangles.push_back({vertex(i, j), vertex(i + 1, j), vertex(i + 1, j + 1)});
      mesh.triangles.push_back({vertex(i, j), vertex(i + 1, j + 1), vertex(i, j + 1)});
    }
  }
  mesh.materialOfTriangle.assign(mesh.triangles.size(), material);
  return mesh;
}

TriangleMesh makeUvSphere(double radius, long triangleCount, std::uint32_t material) {
  if (triangleCount < 8 || triangleCount % 2 != 0) {
    throw InputError(fmt::format("a sphere needs an even triangle count >= 8, got {}", triangleCount));
  }
  if (!(radius > 0)) throw InputError(fmt::format("a sphere needs a positive radius, got {} m", radius));
  const long product = triangleCount / 2;  // segments · (bands − 1), bands of latitude
  const long bands = divisorClosestToAspect(product, 2.0) + 1;
  const long segments = product / (bands - 1);
  if (bands < 3 || segments < 3) {
    throw InputError(
        fmt::format("a sphere of {} triangles cannot be split as 2·segments·(rings−1) with "
                    "segments >= 3 and rings >= 3; choose a count with more divisors, e.g. 2400",
                    triangleCount));
  }
  TriangleMesh mesh;
  mesh.vertices.emplace_back(0, 0, radius);  // north pole
  for (long ring = 1; ring < bands; ++ring) {
    const double theta = kPi * ring / bands;
    for (long s = 0; s < segments; ++s) {
      const double phi = 2 * kPi * s / segments;
      mesh.vertices.emplace_back(radius * std::sin(theta) * std::cos(phi), radius * std::sin(theta) * std::sin(phi),
                                 radius * std::cos(theta));
    }
  }
  mesh.vertices.emplace_back(0, 0, -radius);  // south pole
  const auto southPole = static_cast<std::uint32_t>(mesh.vertices.size() - 1);
  const auto vertex = [&](long ring, long s) {  // ring in 1..bands−1
    return static_cast<std::uint32_t>(1 + (ring - 1) * segments + (s % segments));
  };
  for (long s = 0; s < segments; ++s) mesh.triangles.push_back({0, vertex(1, s), vertex(1, s + 1)});
  for (long ring = 1; ring + 1 < bands; ++ring) {
    for (long s = 0; s < segments; ++s) {
      mesh.triangles.push_back({vertex(ring, s), vertex(ring + 1, s), vertex(ring + 1, s + 1)});
      mesh.triangles.push_back({vertex(ring, s), vertex(ring + 1, s + 1), vertex(ring, s + 1)});
    }
  }
  for (long s = 0; s < segments; ++s)
    mesh.triangles.push_back({southPole, vertex(bands - 1, s + 1), vertex(bands - 1, s)});
  mesh.materialOfTriangle.assign(mesh.triangles.size(), material);
  return mesh;
}

TriangleMesh readRectangle(const JsonReader& item, std::uint32_t material, const std::string&) {
  const std::vector<double> size = item.numbers("size_m", 2);
  const long facets = item.integer("facets", 2, 2'000'000'000);
  requireMemory(kLeastBytesPerFacet * static_cast<double>(facets), item.where("facets"),
                fmt::format("a run with {} facets", facets));
  return builtAt(item, "facets", [&] { return makeRectangle(size[0], size[1], facets, material); });
}

TriangleMesh readUvSphere(const JsonReader& item, std::uint32_t material, const std::string&) {
  const double radius = item.number("radius_m");
  const long triangles = item.integer("triangles", 8, 2'000'000'000);
  requireMemory(kLeastBytesPerFacet * static_cast<double>(triangles), item.where("triangles"),
                fmt::format("a run with {} facets", triangles));
  return builtAt(item, "triangles", [&] { return makeUvSphere(radius, triangles, material); });
}

}  // namespace plenoscene
