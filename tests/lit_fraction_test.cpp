// The lit fraction of facets a shadow edge cuts (irradiance/lit_fraction.h), against the
// exact area of each ground triangle on the sunlit side of a straight shadow edge.
#include "core/units.h"
#include "irradiance/lit_fraction.h"
#include "irradiance/open_irradiance.h"
#include "scene_fixtures.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace plenoscene;
using namespace plenoscene::test;

namespace {

// The area of the part of triangle abc (in x, y) where n·p ≥ d, by clipping the polygon
// with the half-plane (Sutherland–Hodgman, one plane).
double areaOnSide(const std::vector<std::pair<double, double>>& polygon, double nx, double ny, double d) {
  std::vector<std::pair<double, double>> clipped;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const auto [x1, y1] = polygon[i];
    const auto [x2, y2] = polygon[(i + 1) % polygon.size()];
    const double s1 = nx * x1 + ny * y1 - d, s2 = nx * x2 + ny * y2 - d;
    if (s1 >= 0) clipped.push_back({x1, y1});
    if ((s1 >= 0) != (s2 >= 0)) {
      const double t = s1 / (s1 - s2);
      clipped.push_back({x1 + t * (x2 - x1), y1 + t * (y2 - y1)});
    }
  }
  double area = 0;
  for (std::size_t i = 0; i < clipped.size(); ++i) {
    const auto [x1, y1] = clipped[i];
    const auto [x2, y2] = clipped[(i + 1) % clipped.size()];
    area += x1 * y2 - x2 * y1;
  }
  return std::abs(area) / 2;
}

}  // namespace

TEST_CASE("Lit fraction: ground triangles cut by a straight shadow edge get their lit area's share of E_dir",
          "[lit_fraction]") {
  // Sun at the zenith; a large horizontal roof 1 m above the ground, rotated by 20°, covers
  // the half-plane n·p < 0 with n = (cos 20°, sin 20°): its shadow edge is that line.
  // Reference: E_dir = τd E0 × (area of the triangle with n·p ≥ 0) / (triangle area). The
  // estimates are honest when the true error is below E_dir_err on at least 90 % of the
  // facets with an estimate and their RMS is at most 3 times the RMS error.
  json document = baseScene();
  const double angle = radiansFromDegrees(20);
  const double nx = std::cos(angle), ny = std::sin(angle);
  document["geometry"] =
      json::array({rectangle(10, 10, 800), rectangle(40, 40, 2, {-20 * nx, -20 * ny, 1}, {0, 0, 20})});
  const Scene scene = makeScene(document);
  const RayTracer tracer(scene.mesh, scene.facets);
  StageStats stats;
  SpectralField E_dir = computeDirectIrradiance(scene, tracer, stats);
  SpectralField E_dir_err("E_dir_err", "W m-2 nm-1", scene.grid, scene.facets.size());
  std::vector<std::uint32_t> ground(800);
  for (std::uint32_t f = 0; f < 800; ++f) ground[f] = f;
  std::vector<double> floor;
  for (double E : openHorizontalIrradiance(scene)) floor.push_back(0.05 * E);
  const LitFractionSummary summary =
      averageOverShadowEdges(scene, tracer, WorkRange::all(scene.facets.size()), ground,
                             scene.accuracy.componentShare(), floor, E_dir, E_dir_err, stats);
  const double full = linear(1.2, 1.8, 450) * linear(0.5, 0.8, 450);  // τd E0 at 450 nm, cos θs' = 1
  std::size_t cut = 0, detected = 0, covered = 0;
  double worst = 0, errorSquares = 0, estimateSquares = 0;
  for (std::size_t f = 0; f < 800; ++f) {
    const auto& t = scene.mesh.triangles[f];
    std::vector<std::pair<double, double>> polygon;
    for (int k = 0; k < 3; ++k) polygon.push_back({scene.mesh.vertices_m[t[k]].x, scene.mesh.vertices_m[t[k]].y});
    const double fraction = areaOnSide(polygon, nx, ny, 0) / scene.facets.area_m2[f];
    const double error = (E_dir.at(f, 0) - full * fraction) / full;
    worst = std::max(worst, std::abs(error));
    if (fraction > 1e-6 && fraction < 1 - 1e-6) ++cut;
    if (E_dir_err.at(f, 0) > 0) {  // a shadow edge found
      ++detected;
      covered += std::abs(error) <= E_dir_err.at(f, 0) / full;
      errorSquares += error * error;
      estimateSquares += std::pow(E_dir_err.at(f, 0) / full, 2);
    }
  }
  CAPTURE(cut, detected, covered, worst, std::sqrt(errorSquares / detected), std::sqrt(estimateSquares / detected));
  CHECK(cut > 20);
  CHECK(summary.facetsCut >= detected);  // a facet whose pairs all agree has a zero estimate
  // Against the centroid ray's error of up to 1 on a cut facet. A sliver of a few percent
  // of a facet can fall between the 128 points of its start: it is the largest error left.
  CHECK(worst < 0.05);
  // Refinement on the edge meets the direct stage's share of the tolerance, in RMS over the
  // facets it found cut.
  CHECK(std::sqrt(errorSquares / detected) <= scene.accuracy.componentShare());
  CHECK(covered >= 0.9 * detected);
  CHECK(std::sqrt(estimateSquares) <= 3 * std::sqrt(errorSquares));
}
