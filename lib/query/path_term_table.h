// τu and L_path of formula (14) for the many paths of one query, tabulated: a direct
// Atmosphere::path() call costs 3–12 µs with the built-in sky at visible wavelengths and up
// to milliseconds with band absorption or many channels; an image has a million paths.
//
// A path from surface point P to sensor S is described by four coordinates: the
// direction u = (S − P)/t toward the sensor, as its stereographic projection (a, b) from
// the direction opposite the paths' mean direction (least distorted where the query
// looks, smooth everywhere but at that pole, no trigonometry), the logarithm of the
// length t, and a height: that of S when the sensors' heights vary less than the
// surface points' (a pinhole, a pushbroom or an orthographic view at a fixed altitude
// have one, and that axis needs a single node), else that of P. The horizontal position
// of that end is taken at the centre of the query's sensors or surface points: the
// atmospheres are horizontally uniform (the clear sky's spherical Earth moves the
// altitude by x²/2R over a horizontal offset x, 0.8 mm at 100 m), and the other end follows
// from the direction and length. Tabulated are −ln(τu)/t and L_path/t, which vary
// slowly with t.
//
// Direct calls are made on a tensor grid of Chebyshev–Lobatto nodes over the ranges the
// query's paths span, as many per axis as a one-dimensional convergence test along that
// axis asks for; the Chebyshev interpolant fills a grid 8 times finer in (a, b), read
// bilinearly there and by the interpolant itself in ln t and the sensor's z. The table then checks
// itself against direct calls on 24 paths of the query and doubles the nodes while the
// largest relative error exceeds the tolerance and the call budget allows; quality()
// states what it reached.
// Shared read-only once built; at() is thread-safe.
#pragma once

#include "atmosphere/atmosphere.h"

#include <array>
#include <functional>
#include <vector>

namespace plenoscene {

struct PathGeometry {
  Vec3d surface_m;  // local frame
  Vec3d sensor_m;
};

struct PathTableQuality {
  std::array<int, 4> nodes{};       // Chebyshev nodes in a, b, ln t, height
  std::size_t atmosphereCalls = 0;  // building and checking
  std::size_t checkedPaths = 0;
  double largestTauError = 0;           // |Δτu| / τu over the check paths and channels
  double largestPathRadianceError = 0;  // |ΔL_path| / L_path
  double tolerance = 0;
  double seconds = 0;
};

class PathTermTable {
 public:
  // `pathOf(i)`, i < count: the query's paths (their ranges and the check paths come from
  // them; paths of zero length are left out: τu = 1, L_path = 0 exactly).
  // `localToWorld_m` is added to local points before the atmosphere sees them.
  PathTermTable(const Atmosphere& atmosphere, const Vec3d& localToWorld_m, std::size_t count,
                const std::function<PathGeometry(std::size_t)>& pathOf, std::vector<std::size_t> channels,
                double tolerance = 1e-4, std::size_t callBudget = 16000);

  // τu and L_path (W m-2 sr-1 nm-1) for the table's channels into tau[c], L[c].
  void at(const PathGeometry& path, double* tau, double* L) const;
  const PathTableQuality& quality() const { return quality_; }

 private:
  struct Axis {
    double lo = 0, hi = 0;
    int nodes = 1;  // Chebyshev–Lobatto nodes
    int fine = 1;   // points of the fine grid
  };
  std::array<double, 4> coordinates(const PathGeometry& path, double& length) const;
  void build(const Atmosphere& atmosphere);
  void valuesAt(const Atmosphere& atmosphere, const std::array<double, 4>& x, double* q) const;
  int resolveAxis(const Atmosphere& atmosphere, int k, double tolerance, std::size_t& calls) const;
  double nodeOf(const Axis& axis, int j) const;

  Vec3d localToWorld_m_;
  std::vector<std::size_t> channels_;
  Vec3d centre_ = Vec3d(0, 0, 1), across1_ = Vec3d(1, 0, 0), across2_ = Vec3d(0, 1, 0);  // projection frame
  double centreX_m_ = 0,
         centreY_m_ = 0;       // of the anchored ends: the sensors' with sensorHeight_, else the surface points'
  bool sensorHeight_ = false;  // the height axis is the sensor's (else the surface point's)
  std::array<Axis, 4> axes_;
  std::vector<double> fine_;  // [((a·B + b)·T + t)·Z + z][quantity], quantity = 2·channels
  PathTableQuality quality_;
};

}  // namespace plenoscene
