#include "atmosphere/cie_sky.h"

#include "core/units.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace plenoscene {

const builtin::CieSkyParameters& cieSkyType(int type) {
  for (const auto& p : builtin::kCieStandardSkies) {
    if (p.type == type) return p;
  }
  throw std::out_of_range("CIE standard general sky type must be 1..15");
}

double cieRelativeLuminance(const builtin::CieSkyParameters& p, double Z, double chi) {
  const double cosZ = std::cos(Z);
  const double gradation = cosZ > 1e-9 ? 1 + p.a * std::exp(p.b / cosZ) : 1.0;  // φ(90°) = 1 (b < 0)
  const double c = std::cos(chi);
  const double indicatrix = 1 + p.c * (std::exp(p.d * chi) - std::exp(p.d * kPi / 2)) + p.e * c * c;
  return std::max(0.0, gradation * indicatrix);
}

std::vector<double> griddedSkyCosineWeights(const std::vector<double>& z, const std::vector<double>& a) {
  // Zenith: ∫ over each cell of the hat functions times cos θ sin θ = sin 2θ / 2.
  std::vector<double> wz(z.size(), 0.0);
  for (std::size_t i = 0; i + 1 < z.size(); ++i) {
    const double lo = z[i], hi = z[i + 1], width = hi - lo;
    const double I0 = (std::cos(2 * lo) - std::cos(2 * hi)) / 4;                                  // ∫ sin2θ/2
    const double I1 = -width * std::cos(2 * hi) / 4 + (std::sin(2 * hi) - std::sin(2 * lo)) / 8;  // ∫ (θ−lo) sin2θ/2
    wz[i] += I0 - I1 / width;
    wz[i + 1] += I1 / width;
  }
  // Azimuth: periodic hat functions integrate to half of the two neighbouring gaps.
  std::vector<double> wa(a.size(), 2 * kPi);
  if (a.size() > 1) {
    for (std::size_t j = 0; j < a.size(); ++j) {
      const double before = j == 0 ? a[0] + 2 * kPi - a.back() : a[j] - a[j - 1];
      const double after = j + 1 == a.size() ? a[0] + 2 * kPi - a[j] : a[j + 1] - a[j];
      wa[j] = 0.5 * (before + after);
    }
  }
  std::vector<double> w;
  w.reserve(z.size() * a.size());
  for (double x : wz) {
    for (double y : wa) w.push_back(x * y);
  }
  return w;
}

std::unique_ptr<GriddedSky> makeCieSky(const builtin::CieSkyParameters& p, const Sun& sun,
                                       const std::vector<double>& Ed, double zenithStep, double azimuthStep) {
  const int nz = std::max(2, static_cast<int>(std::ceil(kPi / 2 / zenithStep - 1e-9)));
  std::vector<double> zenith;
  for (int i = 0; i <= nz; ++i) zenith.push_back(kPi / 2 * i / nz);
  // The sun's zenith as a grid line, unless a node is already close.
  const double Zs = sun.zenith_rad;
  if (Zs > 0 && Zs < kPi / 2) {
    const auto near =
        std::find_if(zenith.begin(), zenith.end(), [&](double z) { return std::abs(z - Zs) < 0.1 * kPi / 2 / nz; });
    if (near == zenith.end()) zenith.insert(std::upper_bound(zenith.begin(), zenith.end(), Zs), Zs);
  }
  const int na = std::max(1, static_cast<int>(std::round(2 * kPi / azimuthStep)));
  std::vector<double> azimuth;
  for (int j = 0; j < na; ++j) {
    double a = std::fmod(sun.azimuth_rad + 2 * kPi * j / na, 2 * kPi);
    if (a < 0) a += 2 * kPi;
    if (a >= 2 * kPi) a = 0;
    azimuth.push_back(a);
  }
  std::sort(azimuth.begin(), azimuth.end());
  const Vec3d s = sun.towardSun();
  std::vector<double> shape;
  for (double z : zenith) {
    for (double a : azimuth) {
      const Vec3d d = directionFromAngles(z, a);
      const double chi = std::acos(std::clamp(d ^ s, -1.0, 1.0));
      shape.push_back(cieRelativeLuminance(p, z, chi));
    }
  }
  const std::vector<double> w = griddedSkyCosineWeights(zenith, azimuth);
  double integral = 0;
  for (std::size_t n = 0; n < shape.size(); ++n) integral += w[n] * shape[n];
  std::vector<std::vector<double>> perNode(shape.size(), std::vector<double>(Ed.size(), 0.0));
  for (std::size_t n = 0; n < shape.size(); ++n) {
    for (std::size_t c = 0; c < Ed.size(); ++c) perNode[n][c] = integral > 0 ? Ed[c] * shape[n] / integral : 0.0;
  }
  return std::make_unique<GriddedSky>(std::move(zenith), std::move(azimuth), std::move(perNode));
}

}  // namespace plenoscene
