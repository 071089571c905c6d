// Everything a simulation needs, read from a scene file (docs/scene-format.md): facets
// in the local frame, materials, sun, atmosphere sampled on the spectral grid, settings.
#pragma once

#include "atmosphere/atmosphere.h"
#include "atmosphere/sun.h"
#include "core/quadrature_rules.h"
#include "core/spectral_grid.h"
#include "reflectance/material.h"
#include "scene/effects_settings.h"
#include "scene/facet_table.h"
#include "scene/sensor_bands.h"

#include <nlohmann/json_fwd.hpp>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace plenoscene {

// accuracy.sky (scene-format.md §8): how formula (5) and the visibility kept for (13) are sampled.
struct SkySampling {
  SkyMethod method = SkyMethod::ErrorControlled;
  QuadratureRule zenithRule = QuadratureRule::GaussLegendre;  // product rule: n_θ × n_φ nodes
  int zenithSamples = 6;
  int azimuthSamples = 30;
  // The Fibonacci lattice's N: the rule itself (Lattice), or the directions whose visibility
  // bits formula (13) keeps per facet (ErrorControlled).
  int latticeDirections = 180;
  // Error control (stratified_sky_irradiance.h): n1 zenith strata at the start (× 4 n1 in
  // azimuth), the depth limit of 2 × 2 splits, the sky's target error relative to the
  // reference of accuracy.tolerance (0: its share of it).
  int zenithStrata = 8;
  int maxDepth = 5;
  double tolerance = 0;
  std::uint64_t seed = 1;

  // `samples` split as n_θ × n_φ with n_φ ≈ 4 n_θ (the azimuth range is four times the
  // zenith range): n_θ is the divisor of `samples` closest to √(samples/4), at least 2
  // for the trapezoid rule (whose end points carry no weight).
  static SkySampling fromTotal(QuadratureRule rule, long samples);
  static SkySampling productRule(QuadratureRule rule, int zenithSamples, int azimuthSamples);
};

// accuracy.tolerance (docs/accuracy.md): the error of each facet's E_in relative to the
// larger of its E_in and 5 % of an open horizontal facet's E_in. The estimated errors of
// the components (sky, direct, background) add in quadrature, each given an equal share.
struct AccuracySettings {
  double tolerance = 2e-3;
  // accuracy.shadow_edges: "area" (the default: the lit fraction of every facet a shadow edge
  // may cut, lit_fraction.h) or "centroid" (one ray from the centroid).
  bool areaAveragedShadowEdges = true;
  static constexpr double kDarkFloor = 0.05;  // of an open horizontal facet's E_in
  static constexpr double kCoverage = 2;      // an error estimate is 2 standard errors (≈ 95 % of a normal error)
  static constexpr int kComponents = 3;       // sky, direct, background
  double componentShare() const;              // tolerance / √kComponents
};

// Formulas (6)–(12): the background estimator and bounces (accuracy.background).
struct BackgroundSettings {
  enum class Estimator { None, Gathering, Exact };
  Estimator estimator = Estimator::Gathering;
  int raysPerFacet = 64;            // gathering K: fixed, or the start of error control
  bool errorControlledRays = true;  // gathering: more rays where the error exceeds the share (no "rays" key)
  int maxRaysPerFacet = 1024;       // error control's limit
  double nearFieldRatio = 30;       // exact: contour form factor for r < ratio · √s (point form error ~ 0.1/ratio²)
  int bounces = 0;          // 0: as effects.further_bounces decides (auto: until the bound on the rest < tolerance)
  int maxBounces = 50;      // auto mode stops here at the latest
  double tolerance = 1e-3;  // of the bounce decision, relative to each facet's E_in; default: effects tolerance
  bool skyViaBackground = true;  // false: never propagate the sky part of (6) (= effects sky_via_background off)
  std::uint64_t seed = 1;
};

// The light-field store (lightfield.vdb): lobes per voxel and wavelength.
struct StoreSettings {
  bool enabled = true;
  std::string basis = "sh";  // "sh" (real spherical harmonics) or "healpix" (radiance at equal-area directions)
  int order = 4;             // SH degree, or HEALPix N_side
  double voxelSize_m = 0;    // 0: twice the median facet edge
  bool halfFloats = false;
  int sheetOrder = 4;  // SH degree of the sheets' diffuse lobes
  // Largest relative RMS residual of any voxel's or sheet's lobes in the store's spectral
  // basis (store/spectral_basis_fit.h); 0: one lobe per channel, never a basis.
  double spectralTolerance = 1e-3;
};

// Probe facets of `plenoscene study` named in the scene (study.probes): the facet whose
// centroid is nearest each world point. Probes not named are chosen from the geometry.
struct StudySettings {
  std::vector<std::pair<std::string, Vec3d>> probePoints_m;  // probe key, world point (m)
};

struct PreviewSettings {
  bool enabled = true;
  int size_px = 640;
  std::vector<std::size_t> channels;  // indices into the spectral grid
};

// A sensor's bands (`sensor_bands`): the band-integrated fields are made from the simulated
// wavelengths with `weights` (band_wavelengths.h).
struct SensorBandSettings {
  SensorBands bands;                         // sorted by centroid, as `channels`
  SpectralGrid channels;                     // one named channel per band, at its centroid
  std::vector<std::vector<double>> weights;  // [band][simulated channel]
  std::vector<double> largestError;          // of each band's integral on the simulated grid
  SpectralGrid reference;                    // where that error's reference integrals were taken
  double tolerance = 1e-3;                   // for choosing the wavelengths
  bool wavelengthsChosen = false;            // the grid was chosen for the bands (no `wavelengths` key)
};

struct Scene {
  std::string file;  // as given, for messages and reports
  std::string name;
  std::string description;
  SpectralGrid grid;
  std::optional<SensorBandSettings> sensorBands;
  std::vector<Material> materials;
  Sun sun;
  std::shared_ptr<const Atmosphere> atmosphere;
  // The "sun" and "atmosphere" objects with every file they name carried as text
  // (atmosphere/embedded_atmosphere.h): what a store keeps to rebuild them.
  std::shared_ptr<const nlohmann::json> atmosphereModel;
  // The "materials" object with every file it names carried as text
  // (reflectance/embedded_materials.h): what a store keeps to evaluate formula (13) later.
  std::shared_ptr<const nlohmann::json> materialsModel;
  AccuracySettings accuracy;
  SkySampling sky;
  BackgroundSettings background;
  EffectsSettings effects;
  PreviewSettings previews;
  StoreSettings store;
  StudySettings study;
  // Directions toward which `simulate` writes L_o (formula 13): world zenith and
  // azimuth of the direction toward the viewer, radians.
  std::vector<std::pair<double, double>> viewDirections_rad;
  std::string crs;  // coordinate reference system of world coordinates, if stated
  LocalMesh mesh;
  FacetTable facets;
};

// Throws InputError naming the file and key for anything invalid.
Scene loadScene(const std::string& path);

// The same from an already parsed document; `file` names it in messages and relative
// paths (OBJ files) are resolved against `baseDirectory`.
Scene sceneFromJson(const nlohmann::json& document, const std::string& file, const std::string& baseDirectory);

}  // namespace plenoscene
