// The generated terrain's height z = h(x, y) in metres: fractional Brownian motion (fBm)
// of value noise (Musgrave, in Ebert et al., "Texturing and Modeling", 3rd ed. 2003, ch. 16),
//   h₀(x, y) = A · Σ_o g^o · n(2^o x / λ, 2^o y / λ) / Σ_o g^o,
// n a lattice value noise in [−1, 1] with quintic fade, g = ½ the gain per octave, λ the
// base wavelength; then flattened to a plateau over a rectangle (the sports ground) and
// blended back to h₀ by a smoothstep over `blend_m` around it.
#pragma once

#include <cstdint>

namespace plenoscene {

struct AxisRectangle {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // m
  double width() const { return x1 - x0; }
  double depth() const { return y1 - y0; }
  double area() const { return width() * depth(); }
  bool contains(double x, double y) const { return x >= x0 && x <= x1 && y >= y0 && y <= y1; }
  // Euclidean distance from (x, y) to the rectangle, 0 inside.
  double distanceTo(double x, double y) const;
};

struct ReliefSettings {
  double amplitude_m = 3;    // A: heights stay within ±A
  double wavelength_m = 80;  // λ of the first octave
  int octaves = 5;
  double gain = 0.5;
};

class TerrainRelief {
 public:
  TerrainRelief(const ReliefSettings& settings, std::uint64_t seed);

  // h₀: the fBm alone.
  double natural(double x, double y) const;

  // Flattens h to h₀ at the rectangle's centre inside `flat`, blending over `blend_m`.
  void flatten(const AxisRectangle& flat, double blend_m);

  double height(double x, double y) const;

 private:
  double valueNoise(double x, double y, int octave) const;

  ReliefSettings settings_;
  std::uint64_t seed_;
  bool flattened_ = false;
  AxisRectangle flat_;
  double blend_m_ = 0;
  double plateau_m_ = 0;
};

}  // namespace plenoscene
