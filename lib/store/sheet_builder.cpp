#include "store/sheet_builder.h"

#include "core/units.h"
#include "irradiance/direct_irradiance.h"
#include "irradiance/open_irradiance.h"

#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <cmath>

namespace plenoscene {
namespace {

using Voxel = std::array<std::int32_t, 3>;

// What the clustering compares, per facet.
struct Clustering {
  const Scene& scene;
  const SpectralField& E_dir;
  const SpectralField& E_diffuse;
  std::vector<double> beam;       // τd E0, W m-2 nm-1
  std::vector<double> darkFloor;  // 5 % of an open horizontal facet's E_in
  std::vector<float> F;           // lit fraction per facet
  Vec3d toSun;
  bool sunlit;  // some channel has a direct beam
  double tolerance;
  double normalSpread;  // cosine

  double sunCosine(std::size_t f) const { return std::max(0.0, toDouble(scene.facets.normal[f]) ^ toSun); }

  // Within half the tolerance of the seed, so within about the tolerance of the sheet's
  // mean; facets that face the sun never share a sheet with facets that do not (the sheet's
  // lit fraction would dilute the sun on the ones that do).
  bool agree(std::uint32_t i, std::uint32_t seed) const {
    const FacetTable& facets = scene.facets;
    if (facets.material[i] != facets.material[seed]) return false;
    if (!scene.materials[facets.material[i]].reflectance->isotropic() &&
        (toDouble(facets.normal[i]) ^ toDouble(facets.normal[seed])) < normalSpread)
      return false;
    const double cosine = sunCosine(i), seedCosine = sunCosine(seed);
    if (sunlit && (cosine > 0) != (seedCosine > 0)) return false;
    for (std::size_t c = 0; c < beam.size(); ++c) {
      const double ref = 0.5 * tolerance * std::max(double(E_dir.at(i, c)) + E_diffuse.at(i, c), darkFloor[c]);
      if (std::abs(F[i] - F[seed]) * beam[c] * std::max(cosine, seedCosine) > ref) return false;
      if (std::abs(double(E_diffuse.at(i, c)) - E_diffuse.at(seed, c)) > ref) return false;
    }
    return true;
  }
};

// F = E_dir / (τd E0 cos θs'), read on the channel of the strongest beam.
std::vector<float> litFractions(const Scene& scene, const SpectralField& E_dir, const std::vector<double>& beam) {
  std::vector<float> F(scene.facets.size(), 0.f);
  if (beam.empty()) return F;
  const std::size_t c = std::max_element(beam.begin(), beam.end()) - beam.begin();
  if (beam[c] <= 0) return F;
  const Vec3d toSun = scene.sun.towardSun();
  for (std::size_t f = 0; f < F.size(); ++f) {
    const double cosine = toDouble(scene.facets.normal[f]) ^ toSun;
    if (scene.facets.valid[f] && cosine > 0) F[f] = float(std::clamp(E_dir.at(f, c) / (beam[c] * cosine), 0.0, 1.0));
  }
  return F;
}

Voxel voxelOf(const Vec3f& p, double h) {
  return {static_cast<std::int32_t>(std::floor(p.x / h + 0.5)), static_cast<std::int32_t>(std::floor(p.y / h + 0.5)),
          static_cast<std::int32_t>(std::floor(p.z / h + 0.5))};
}

struct VoxelFacets {
  std::vector<std::pair<Voxel, std::uint32_t>> entries;  // sorted by voxel
  std::vector<std::size_t> start;                        // per voxel, into entries; one more at the end
};

VoxelFacets facetsByVoxel(const FacetTable& facets, double h) {
  VoxelFacets v;
  for (std::size_t f = 0; f < facets.size(); ++f) {
    if (facets.valid[f]) v.entries.push_back({voxelOf(facets.centroid_m[f], h), static_cast<std::uint32_t>(f)});
  }
  tbb::parallel_sort(v.entries.begin(), v.entries.end());
  for (std::size_t e = 0; e < v.entries.size(); ++e) {
    if (e == 0 || v.entries[e].first != v.entries[e - 1].first) v.start.push_back(e);
  }
  v.start.push_back(v.entries.size());
  return v;
}

// Σ a_i Lo_d,i(ω) / Σ a_i over the members that face ω, at the basis's sample directions,
// then fitted where some member faces ω; an isotropic material's lobe is its constant.
void fitDiffuseLobe(const Clustering& cl, const OutgoingRadiance& radiance, const SphericalHarmonicsBasis& basis,
                    const std::vector<std::uint32_t>& members, float* lobe) {
  const Scene& scene = cl.scene;
  const FacetTable& facets = scene.facets;
  const std::size_t C = scene.grid.size(), N = basis.size();
  const bool isotropic = scene.materials[facets.material[members.front()]].reflectance->isotropic();
  std::vector<std::uint32_t> group;
  std::vector<float> areas;
  std::vector<bool> done(members.size(), false);
  const std::vector<Vec3d>& samples = basis.sampleDirections();
  const std::size_t D = isotropic ? 1 : samples.size();
  std::vector<double> sum(D * C, 0.0), weight(D, 0.0);
  std::vector<float> L;
  for (std::size_t m = 0; m < members.size(); ++m) {  // facets of one normal cost one evaluation (towardSum)
    if (done[m]) continue;
    group.clear();
    areas.clear();
    const Vec3f n = facets.normal[members[m]];
    for (std::size_t j = m; j < members.size(); ++j) {
      if (done[j] || facets.normal[members[j]] != n) continue;
      done[j] = true;
      group.push_back(members[j]);
      areas.push_back(facets.area_m2[members[j]]);
    }
    const std::vector<Vec3d> directions = isotropic ? std::vector<Vec3d>{toDouble(n)} : samples;
    L.resize(D * C);
    radiance.towardSum(group.data(), areas.data(), group.size(), directions, L.data(), true, LightTerms::Diffuse);
    double area = 0;
    for (float a : areas) area += a;
    for (std::size_t d = 0; d < D; ++d) {
      if ((toDouble(n) ^ directions[d]) <= 0) continue;
      weight[d] += area;
      for (std::size_t c = 0; c < C; ++c) sum[d * C + c] += L[d * C + c];
    }
  }
  std::fill_n(lobe, C * N, 0.f);
  if (isotropic) {  // Y_00 = 1/(2√π)
    for (std::size_t c = 0; c < C; ++c) lobe[c * N] = float(sum[c] / weight[0] * 2 * std::sqrt(kPi));
    return;
  }
  std::vector<float> values(D * C, 0.f), fitWeights(D, 0.f);
  for (std::size_t d = 0; d < D; ++d) {
    if (weight[d] <= 0) continue;
    fitWeights[d] = 1;
    for (std::size_t c = 0; c < C; ++c) values[d * C + c] = float(sum[d * C + c] / weight[d]);
  }
  basis.fit(values.data(), C, fitWeights.data(), lobe);
}

}  // namespace

SurfaceSheets buildSurfaceSheets(const Scene& scene, const OutgoingRadiance& radiance,
                                 const SphericalHarmonicsBasis& basis, double voxelSize_m, double tolerance) {
  const FacetTable& facets = scene.facets;
  Clustering cl{scene,
                radiance.directIrradiance(),
                radiance.diffuseIrradiance(),
                sunBeamIrradiance(scene),
                openHorizontalIrradiance(scene),
                {},
                scene.sun.towardSun(),
                false,
                tolerance,
                std::cos(radiansFromDegrees(kSheetNormalSpread_deg))};
  for (double& f : cl.darkFloor) f *= AccuracySettings::kDarkFloor;
  cl.sunlit = std::any_of(cl.beam.begin(), cl.beam.end(), [](double b) { return b > 0; });
  cl.F = litFractions(scene, cl.E_dir, cl.beam);
  const VoxelFacets byVoxel = facetsByVoxel(facets, voxelSize_m);
  const std::size_t V = byVoxel.start.size() - 1, C = scene.grid.size(), N = basis.size();

  // Greedy clustering per voxel: the local sheet of every entry, and each voxel's count.
  std::vector<std::uint32_t> localSheet(byVoxel.entries.size());
  std::vector<std::uint32_t> firstSheet(V + 1, 0);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, V, 64), [&](const auto& range) {
    std::vector<std::uint32_t> seeds;
    for (std::size_t v = range.begin(); v != range.end(); ++v) {
      seeds.clear();
      for (std::size_t e = byVoxel.start[v]; e < byVoxel.start[v + 1]; ++e) {
        const std::uint32_t f = byVoxel.entries[e].second;
        std::size_t s = 0;
        while (s < seeds.size() && !cl.agree(f, seeds[s])) ++s;
        if (s == seeds.size()) seeds.push_back(f);
        localSheet[e] = static_cast<std::uint32_t>(s);
      }
      firstSheet[v + 1] = static_cast<std::uint32_t>(seeds.size());
    }
  });
  for (std::size_t v = 0; v < V; ++v) firstSheet[v + 1] += firstSheet[v];

  SurfaceSheets sheets;
  const std::size_t S = firstSheet[V];
  sheets.channels = C;
  sheets.order = basis.order();
  sheets.coefficients = N;
  sheets.tolerance = tolerance;
  sheets.voxel.resize(S);
  sheets.centroid_m.resize(S);
  sheets.normal.resize(S);
  sheets.area_m2.resize(S);
  sheets.material.resize(S);
  sheets.litFraction.resize(S);
  sheets.diffuse.assign(S * C * N, 0.f);
  std::vector<std::uint32_t> sheetOfFacet(facets.size(), 0);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, V, 16), [&](const auto& range) {
    std::vector<std::uint32_t> members;
    for (std::size_t v = range.begin(); v != range.end(); ++v) {
      for (std::uint32_t local = 0; local < firstSheet[v + 1] - firstSheet[v]; ++local) {
        const std::size_t s = firstSheet[v] + local;
        members.clear();
        Vec3d normal(0, 0, 0), centroid(0, 0, 0);
        double area = 0, F = 0;
        for (std::size_t e = byVoxel.start[v]; e < byVoxel.start[v + 1]; ++e) {
          if (localSheet[e] != local) continue;
          const std::uint32_t f = byVoxel.entries[e].second;
          members.push_back(f);
          sheetOfFacet[f] = static_cast<std::uint32_t>(s);
          const double a = facets.area_m2[f];
          area += a;
          F += a * cl.F[f];
          normal += toDouble(facets.normal[f]) * a;
          centroid += toDouble(facets.centroid_m[f]) * a;
        }
        sheets.voxel[s] = byVoxel.entries[byVoxel.start[v]].first;
        // Opposite facets of one Lambertian sheet (a thin wall) may cancel: the first one's normal then.
        const Vec3d n = normal.length() > 1e-6 * area ? normal.normalized() : toDouble(facets.normal[members.front()]);
        sheets.normal[s] = toFloat(n);
        sheets.centroid_m[s] = toFloat(centroid / area);
        sheets.area_m2[s] = float(area);
        sheets.material[s] = facets.material[members.front()];
        sheets.litFraction[s] = float(F / area);
        fitDiffuseLobe(cl, radiance, basis, members, &sheets.diffuse[s * C * N]);
      }
    }
  });
  for (std::size_t f = 0; f < facets.size(); ++f) {
    if (!facets.valid[f]) continue;
    const auto& t = scene.mesh.triangles[f];
    sheets.triangles.push_back({scene.mesh.vertices_m[t[0]], scene.mesh.vertices_m[t[1]], scene.mesh.vertices_m[t[2]]});
    sheets.sheetOfTriangle.push_back(sheetOfFacet[f]);
  }
  return sheets;
}

}  // namespace plenoscene
