// The atmosphere as the irradiance stages see it, sampled on the scene's spectral grid:
// E0 (W m⁻² nm⁻¹), τd toward the sun, the downwelling sky radiance Ls
// (W m⁻² sr⁻¹ nm⁻¹) over world directions at the ground, the share of it left above a
// sensor, and the path terms τu, L_path of formula (14) between a surface point and a
// sensor. Models: table_atmosphere.h (tables, inline, CSV or libRadtran),
// clear_sky_atmosphere.h (built in); docs/atmosphere.md.
#pragma once

#include "core/direction.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace plenoscene {

// Sums Σ_k w_k · Ls(ω_k, λ) over sky directions for one facet, then hands the spectrum
// out. One accumulator per thread; not thread-safe.
class SkyAccumulator {
 public:
  virtual ~SkyAccumulator() = default;
  // Adds w_k · Ls(ω_k) for the directions k < count that are not occluded.
  // ω_k: unit world directions from the facet toward the sky element.
  virtual void addVisible(const Vec3d* towardSky_world, const double* weights, const std::uint8_t* occluded,
                          std::size_t count) = 0;
  // Writes Σ w·Ls per channel into out[0..channels) and resets for the next facet.
  virtual void finish(float* out) = 0;
};

// Shared read-only by every thread.
class SkyRadiance {
 public:
  // The model defines sky radiance for world directions whose z (cosine of the world
  // zenith angle) exceeds lowestCoveredZ; elsewhere (e.g. below the horizon) there is
  // no sky, and no visibility ray is needed.
  explicit SkyRadiance(double lowestCoveredZ) : lowestCoveredZ_(lowestCoveredZ) {}
  virtual ~SkyRadiance() = default;
  bool covers(const Vec3d& towardSky_world) const { return towardSky_world.z > lowestCoveredZ_; }
  virtual std::unique_ptr<SkyAccumulator> makeAccumulator() const = 0;
  // Radiance toward one direction, per channel; for tests and reports, not hot loops.
  virtual std::vector<double> radiance(const Vec3d& towardSky_world) const = 0;

 private:
  double lowestCoveredZ_;
};

// Formula (14) terms for one straight path, per channel.
struct PathTerms {
  std::vector<double> transmittance;  // τu, dimensionless
  std::vector<double> radiance;       // L_path, W m⁻² sr⁻¹ nm⁻¹, toward the sensor
};

// Shared read-only by every thread.
class Atmosphere {
 public:
  virtual ~Atmosphere() = default;
  virtual const std::vector<double>& extraterrestrialIrradiance() const = 0;  // E0 per channel
  // τd per channel for the direct beam from a sun at this zenith angle.
  virtual std::vector<double> directTransmittance(double sunZenith_rad) const = 0;
  virtual const SkyRadiance& sky() const = 0;
  // (14) τu and L_path along the straight path from a surface point to a sensor, both in
  // world coordinates (x East, y North, z Up, metres). Altitude above sea level is the
  // atmosphere's "surface_altitude_m" (the altitude of the scene's z = 0) plus z.
  // τu = 1 and L_path = 0 exactly when the two points coincide. Thread-safe.
  virtual PathTerms path(const Vec3d& surface_world_m, const Vec3d& sensor_world_m) const = 0;
  // Per channel, the share of the sky radiance toward `towardSky_world` (unit; 0 unless it
  // goes up) that a sensor at height sensor_world_m.z sees: Ls there over Ls at the ground
  // (world z = 0), 1 at the ground and 0 above the atmosphere (sky_share.h). Taken above the
  // origin: the atmospheres are horizontally uniform. Thread-safe.
  virtual std::vector<double> skyShareAbove(const Vec3d& sensor_world_m, const Vec3d& towardSky_world) const = 0;
  virtual std::string description() const = 0;  // model and source, for reports
};

}  // namespace plenoscene
