#include "irradiance/form_factor.h"

#include "core/units.h"

#include <cmath>

namespace plenoscene {

double differentialAreaToTriangle(const Vec3d& p, const Vec3d& n, const Vec3d& a, const Vec3d& b, const Vec3d& c) {
  // Clip the triangle to the half-space n·(x − p) >= 0: at most 4 vertices remain.
  const Vec3d triangle[3] = {a - p, b - p, c - p};
  Vec3d polygon[4];
  int count = 0;
  for (int k = 0; k < 3; ++k) {
    const Vec3d& u = triangle[k];
    const Vec3d& v = triangle[(k + 1) % 3];
    const double du = n ^ u, dv = n ^ v;
    if (du >= 0) polygon[count++] = u;
    if ((du >= 0) != (dv >= 0)) polygon[count++] = u + (v - u) * (du / (du - dv));
  }
  if (count < 3) return 0;
  double sum = 0;
  for (int k = 0; k < count; ++k) {
    const Vec3d& r0 = polygon[k];
    const Vec3d& r1 = polygon[(k + 1) % count];
    const Vec3d cross = r0 % r1;
    const double crossLength = cross.length();
    if (crossLength <= 0) continue;  // an edge through p or of zero length subtends nothing
    const double gamma = std::atan2(crossLength, r0 ^ r1);
    sum += gamma * (n ^ cross) / crossLength;
  }
  return std::abs(sum) / (2 * kPi);
}

double differentialAreaToSmallFacet(const Vec3d& p, const Vec3d& n, const Vec3d& centroid, const Vec3d& facetNormal,
                                    double area) {
  const Vec3d r = centroid - p;
  const double r2 = r.length2();
  const double distance = std::sqrt(r2);
  const double cosAtElement = (n ^ r) / distance;
  const double cosAtFacet = -(facetNormal ^ r) / distance;
  if (cosAtElement <= 0 || cosAtFacet <= 0) return 0;
  return area * cosAtElement * cosAtFacet / (kPi * r2);  // (9)–(11) with Ω = s cos θ / r²
}

}  // namespace plenoscene
