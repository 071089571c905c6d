#include "study/probes.h"

#include "core/error.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

namespace plenoscene {
namespace {

constexpr double kUpwardNormalZ = 0.999;  // cos 2.6°

struct Kind {
  const char* key;
  const char* label;
};
constexpr Kind kKinds[] = {{"open_ground", "open ground"},
                           {"below_occluder", "ground below the occluder"},
                           {"occluder_bottom", "occluder bottom"},
                           {"occluder_top", "occluder top"}};

double horizontalDistance2(const Vec3f& p, double x, double y) { return (p.x - x) * (p.x - x) + (p.y - y) * (p.y - y); }

// The facet of `candidates` that scores lowest; ties (within 1e-9) keep the lowest id.
std::size_t best(const std::vector<std::size_t>& candidates, const std::function<double(std::size_t)>& score) {
  std::size_t chosen = candidates.front();
  double lowest = score(chosen);
  for (std::size_t f : candidates) {
    const double s = score(f);
    if (s < lowest - 1e-9) chosen = f, lowest = s;
  }
  return chosen;
}

struct Geometry {
  std::vector<std::size_t> ground, occluders, all;
  double centreX = 0, centreY = 0;  // area-weighted footprint centre of the occluders (or of the ground)
};

Geometry classify(const Scene& scene) {
  const FacetTable& facets = scene.facets;
  Geometry g;
  double lowest = std::numeric_limits<double>::infinity(), extent = 0;
  for (std::size_t f = 0; f < facets.size(); ++f) {
    if (!facets.valid[f]) continue;
    g.all.push_back(f);
    const Vec3f& c = facets.centroid_m[f];
    extent = std::max({extent, std::abs(double(c.x)), std::abs(double(c.y)), std::abs(double(c.z))});
    if (facets.normal[f].z > kUpwardNormalZ) lowest = std::min(lowest, double(c.z));
  }
  if (g.all.empty()) throw InputError(scene.file + ": the scene has no valid facet to probe");
  const double tolerance = 1e-4 * (extent + 1);
  for (std::size_t f : g.all) {
    const bool ground = facets.normal[f].z > kUpwardNormalZ && std::abs(facets.centroid_m[f].z - lowest) <= tolerance;
    (ground ? g.ground : g.occluders).push_back(f);
  }
  const std::vector<std::size_t>& footprint = g.occluders.empty() ? g.ground : g.occluders;
  double area = 0;
  for (std::size_t f : footprint) {
    area += facets.area_m2[f];
    g.centreX += facets.area_m2[f] * facets.centroid_m[f].x;
    g.centreY += facets.area_m2[f] * facets.centroid_m[f].y;
  }
  g.centreX /= area, g.centreY /= area;
  return g;
}

// The automatic choice of one kind, or nothing when the geometry lacks it.
bool chooseAutomatically(const Scene& scene, const Geometry& g, const std::string& key, Probe& probe) {
  const FacetTable& facets = scene.facets;
  const auto distance2 = [&](std::size_t f) { return horizontalDistance2(facets.centroid_m[f], g.centreX, g.centreY); };
  const std::string centre = fmt::format("({:.3g}, {:.3g}) m", g.centreX, g.centreY);
  if (key == "open_ground") {
    if (g.ground.empty()) return false;
    if (g.occluders.empty()) {
      probe.facet = best(g.ground, distance2);
      probe.chosenBy =
          "automatic: the ground facet nearest the ground's centre " + centre + " (nothing above the ground)";
    } else {
      probe.facet = best(g.ground, [&](std::size_t f) { return -distance2(f); });
      probe.chosenBy = "automatic: the ground facet farthest from the occluders' footprint centre " + centre;
    }
    return true;
  }
  if (g.occluders.empty()) return false;
  if (key == "below_occluder") {
    if (g.ground.empty()) return false;
    probe.facet = best(g.ground, distance2);
    probe.chosenBy = "automatic: the ground facet nearest below the occluders' footprint centre " + centre;
    return true;
  }
  // Steepest facing first, then nearest the footprint centre: the normal's z is rounded to
  // 1e-6 so that the facets of a pole fan tie.
  const double sign = key == "occluder_bottom" ? 1 : -1;
  probe.facet = best(g.occluders, [&](std::size_t f) {
    return std::round(sign * facets.normal[f].z * 1e6) * 1e3 + distance2(f) / (1 + distance2(f));
  });
  probe.chosenBy = fmt::format("automatic: the occluder facet facing most steeply {} (normal z = {:.4f})",
                               sign > 0 ? "down" : "up", facets.normal[probe.facet].z);
  return true;
}

}  // namespace

std::vector<Probe> chooseProbes(const Scene& scene) {
  const Geometry g = classify(scene);
  const FacetTable& facets = scene.facets;
  std::vector<Probe> probes;
  for (const Kind& kind : kKinds) {
    Probe probe{kind.key, kind.label, 0, ""};
    const auto named = std::find_if(scene.study.probePoints_m.begin(), scene.study.probePoints_m.end(),
                                    [&](const auto& p) { return p.first == kind.key; });
    if (named != scene.study.probePoints_m.end()) {
      const Vec3d local = named->second - scene.mesh.origin_m;
      probe.facet = best(g.all, [&](std::size_t f) {
        const Vec3f& c = facets.centroid_m[f];
        return (Vec3d(c.x, c.y, c.z) - local).length2();
      });
      probe.chosenBy = fmt::format("scene: study.probes.{}_m = [{:g}, {:g}, {:g}]", kind.key, named->second.x,
                                   named->second.y, named->second.z);
    } else if (!chooseAutomatically(scene, g, kind.key, probe)) {
      continue;
    }
    probes.push_back(probe);
  }
  return probes;
}

}  // namespace plenoscene
