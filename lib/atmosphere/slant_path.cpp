#include "atmosphere/slant_path.h"

#include "core/units.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace plenoscene {
namespace {

// 6-point Gauss–Legendre on [-1, 1].
constexpr double kX[6] = {-0.9324695142031521, -0.6612093864662645, -0.2386191860831969,
                          0.2386191860831969,  0.6612093864662645,  0.9324695142031521};
constexpr double kW[6] = {0.1713244923791704, 0.3607615730481386, 0.4679139345726910,
                          0.4679139345726910, 0.3607615730481386, 0.1713244923791704};

constexpr double kGrowth = 1.3;

void addGeometric(std::vector<double>& b, double from, double to, double direction, const PathSpacing& spacing) {
  // Breakpoints from `from` toward `to` with steps growing by kGrowth.
  const double span = std::abs(to - from);
  double step = std::min(spacing.firstStep_m, span / spacing.minimumPieces);
  for (double d = step; d < span; d += step, step *= kGrowth) b.push_back(from + direction * d);
}

}  // namespace

SlantPath::SlantPath(const VerticalProfiles& profiles) : p_(profiles) {
  const double w = p_.ozoneLayerWidth_m;
  ozoneNorm_ = w * std::sqrt(kPi) / 2 * std::erfc((p_.surfaceAltitude_m - p_.ozonePeakAltitude_m) / w);
  top_m_ = std::max(p_.surfaceAltitude_m +
                        40 * std::max({p_.airScaleHeight_m, p_.aerosolScaleHeight_m, p_.waterScaleHeight_m}),
                    p_.ozonePeakAltitude_m + 8 * w);
}

double SlantPath::altitude_m(const Vec3d& q) const {
  const double R = kEarthRadius_m + p_.surfaceAltitude_m;
  return std::sqrt(q.x * q.x + q.y * q.y + (q.z + R) * (q.z + R)) - kEarthRadius_m;
}

Columns SlantPath::density(double h) const {
  const double above = h - p_.surfaceAltitude_m;
  Columns c;
  c.air = std::exp(-above / p_.airScaleHeight_m) / p_.airScaleHeight_m;
  c.aerosol = std::exp(-above / p_.aerosolScaleHeight_m) / p_.aerosolScaleHeight_m;
  c.water = std::exp(-above / p_.waterScaleHeight_m) / p_.waterScaleHeight_m;
  const double x = (h - p_.ozonePeakAltitude_m) / p_.ozoneLayerWidth_m;
  c.ozone = std::exp(-x * x) / ozoneNorm_;
  return c;
}

double SlantPath::distanceToAltitude_m(const Vec3d& start, const Vec3d& d, double altitude_m) const {
  const double R = kEarthRadius_m + p_.surfaceAltitude_m;
  const Vec3d r0(start.x, start.y, start.z + R);  // from the Earth's centre
  const double b = r0 ^ d;
  const double rTop = kEarthRadius_m + altitude_m;
  const double disc = b * b - ((r0 ^ r0) - rTop * rTop);
  return disc > 0 ? -b + std::sqrt(disc) : -std::numeric_limits<double>::infinity();  // passes above the top
}

std::vector<double> SlantPath::breakpoints(const Vec3d& start, const Vec3d& d, double length,
                                           const PathSpacing& spacing) const {
  const double R = kEarthRadius_m + p_.surfaceAltitude_m;
  const double b = Vec3d(start.x, start.y, start.z + R) ^ d;  // from the Earth's centre, along d
  const double sEnd = std::min(length, distanceToAltitude_m(start, d, top_m_));
  if (!(sEnd > 0)) return {0.0};  // starts above the top, going up: nothing to count
  std::vector<double> s{0.0, sEnd};
  addGeometric(s, 0.0, sEnd, +1, spacing);
  if (std::isfinite(length) && length <= sEnd) addGeometric(s, sEnd, 0.0, -1, spacing);
  const double sLow = -b;  // closest approach to the centre
  if (sLow > 0 && sLow < sEnd) {
    s.push_back(sLow);
    addGeometric(s, sLow, 0.0, -1, spacing);
    addGeometric(s, sLow, sEnd, +1, spacing);
  }
  std::sort(s.begin(), s.end());
  s.erase(std::unique(s.begin(), s.end(), [](double a, double c) { return c - a < 1e-9; }), s.end());
  // Split segments that cross the ozone layer into pieces of at most half its width in altitude.
  const double lo = p_.ozonePeakAltitude_m - 4 * p_.ozoneLayerWidth_m;
  const double hi = p_.ozonePeakAltitude_m + 4 * p_.ozoneLayerWidth_m;
  std::vector<double> out{s.front()};
  for (std::size_t i = 0; i + 1 < s.size(); ++i) {
    const double ha = altitude_m(start + d * s[i]), hb = altitude_m(start + d * s[i + 1]);
    const double a = std::max(std::min(ha, hb), lo), c = std::min(std::max(ha, hb), hi);
    const int pieces = c > a ? static_cast<int>(std::ceil((c - a) / (0.5 * p_.ozoneLayerWidth_m))) : 1;
    for (int k = 1; k < pieces; ++k) out.push_back(s[i] + (s[i + 1] - s[i]) * k / pieces);
    out.push_back(s[i + 1]);
  }
  return out;
}

Columns SlantPath::columns(const Vec3d& start, const Vec3d& d, double length, bool* blocked,
                           const PathSpacing& spacing) const {
  const double R = kEarthRadius_m + p_.surfaceAltitude_m;
  const Vec3d r0(start.x, start.y, start.z + R);
  const double b = r0 ^ d;
  if (blocked) {
    // The ground sphere is met if the closest approach lies ahead and below the surface.
    const double closest2 = (r0 ^ r0) - b * b;
    const double sLow = -b;
    *blocked = sLow > 0 && sLow < length && closest2 < R * R * (1 - 1e-12);
  }
  Columns total;
  const std::vector<double> s = breakpoints(start, d, length, spacing);
  for (std::size_t i = 0; i + 1 < s.size(); ++i) {
    const double half = 0.5 * (s[i + 1] - s[i]), mid = 0.5 * (s[i + 1] + s[i]);
    for (int k = 0; k < 6; ++k) {
      Columns n = density(altitude_m(start + d * (mid + half * kX[k])));
      const double w = half * kW[k];
      total.air += w * n.air, total.aerosol += w * n.aerosol, total.water += w * n.water, total.ozone += w * n.ozone;
    }
  }
  return total;
}

std::vector<SlantPath::Node> SlantPath::quadrature(const Vec3d& start, const Vec3d& d, double length,
                                                   const PathSpacing& spacing) const {
  std::vector<Node> nodes;
  const std::vector<double> s = breakpoints(start, d, length, spacing);
  Columns before;  // columns from 0 to the current segment's start
  for (std::size_t i = 0; i + 1 < s.size(); ++i) {
    const double a = s[i], half = 0.5 * (s[i + 1] - s[i]), mid = 0.5 * (s[i + 1] + s[i]);
    Columns segment;
    for (int k = 0; k < 6; ++k) {
      Node node;
      node.s_m = mid + half * kX[k];
      node.weight_m = half * kW[k];
      // Columns from the segment start to this node, by the same rule on [a, node].
      Columns partial;
      const double h2 = 0.5 * (node.s_m - a), m2 = 0.5 * (node.s_m + a);
      for (int j = 0; j < 6; ++j) {
        Columns n = density(altitude_m(start + d * (m2 + h2 * kX[j])));
        const double w = h2 * kW[j];
        partial.air += w * n.air, partial.aerosol += w * n.aerosol, partial.water += w * n.water,
            partial.ozone += w * n.ozone;
      }
      node.fromStart = before;
      node.fromStart += partial;
      Columns n = density(altitude_m(start + d * node.s_m));
      segment.air += node.weight_m * n.air, segment.aerosol += node.weight_m * n.aerosol,
          segment.water += node.weight_m * n.water, segment.ozone += node.weight_m * n.ozone;
      nodes.push_back(node);
    }
    before += segment;
  }
  return nodes;
}

}  // namespace plenoscene
