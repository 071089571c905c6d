#include "generate/terrain_relief.h"

#include "generate/random_stream.h"

#include <algorithm>
#include <cmath>

namespace plenoscene {
namespace {

// Quintic fade 6t⁵ − 15t⁴ + 10t³ (Perlin 2002): zero first and second derivatives at the
// lattice nodes, so the terrain has no creases along lattice lines.
double fade(double t) { return t * t * t * (t * (t * 6 - 15) + 10); }

double smoothstep(double t) {
  t = std::clamp(t, 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

}  // namespace

double AxisRectangle::distanceTo(double x, double y) const {
  const double dx = std::max({x0 - x, 0.0, x - x1});
  const double dy = std::max({y0 - y, 0.0, y - y1});
  return std::hypot(dx, dy);
}

TerrainRelief::TerrainRelief(const ReliefSettings& settings, std::uint64_t seed) : settings_(settings), seed_(seed) {}

// A value in [−1, 1] at each lattice node (hash of seed, octave and node), interpolated.
double TerrainRelief::valueNoise(double x, double y, int octave) const {
  const double fx = std::floor(x), fy = std::floor(y);
  const auto ix = static_cast<std::int64_t>(fx), iy = static_cast<std::int64_t>(fy);
  const auto node = [&](std::int64_t i, std::int64_t j) {
    std::uint64_t h = splitMix64Hash(seed_ ^ splitMix64Hash(static_cast<std::uint64_t>(octave)));
    h = splitMix64Hash(h ^ static_cast<std::uint64_t>(i));
    h = splitMix64Hash(h ^ static_cast<std::uint64_t>(j));
    return static_cast<double>(h >> 11) * 0x1.0p-52 - 1.0;
  };
  const double tx = fade(x - fx), ty = fade(y - fy);
  const double bottom = node(ix, iy) + tx * (node(ix + 1, iy) - node(ix, iy));
  const double top = node(ix, iy + 1) + tx * (node(ix + 1, iy + 1) - node(ix, iy + 1));
  return bottom + ty * (top - bottom);
}

double TerrainRelief::natural(double x, double y) const {
  if (settings_.amplitude_m == 0) return 0;
  double sum = 0, norm = 0, weight = 1, frequency = 1 / settings_.wavelength_m;
  for (int o = 0; o < settings_.octaves; ++o) {
    sum += weight * valueNoise(x * frequency, y * frequency, o);
    norm += weight;
    weight *= settings_.gain;
    frequency *= 2;
  }
  return settings_.amplitude_m * sum / norm;
}

void TerrainRelief::flatten(const AxisRectangle& flat, double blend_m) {
  flat_ = flat;
  blend_m_ = blend_m;
  plateau_m_ = natural(0.5 * (flat.x0 + flat.x1), 0.5 * (flat.y0 + flat.y1));
  flattened_ = true;
}

double TerrainRelief::height(double x, double y) const {
  const double h0 = natural(x, y);
  if (!flattened_) return h0;
  const double s = blend_m_ > 0 ? smoothstep(flat_.distanceTo(x, y) / blend_m_) : (flat_.contains(x, y) ? 0.0 : 1.0);
  return plateau_m_ + s * (h0 - plateau_m_);
}

}  // namespace plenoscene
