// Configuration factors between a differential area and a triangle (METHOD.md §5).
#pragma once

#include "core/direction.h"

namespace plenoscene {

// Exact factor from a differential area at p with unit normal n to the triangle (a, b, c),
// by Lambert's contour integral (Howell, A Catalog of Radiation Heat Transfer
// Configuration Factors, and Sparrow & Cess): F = (1/2π) Σ_edges γ_k · n·(R_k × R_k+1)/|R_k × R_k+1|,
// γ_k the angle subtended by edge k. The part of the triangle below p's tangent plane is
// clipped away first (Sutherland–Hodgman), so F is finite and exact at any distance,
// including for triangles that share an edge or a vertex with the element.
double differentialAreaToTriangle(const Vec3d& p, const Vec3d& n, const Vec3d& a, const Vec3d& b, const Vec3d& c);

// The far-field form of the same factor, with the correct solid angle s·cos θs / r²
// (the paper's formula 10 omits cos θs): F ≈ s · cos θp · cos θs / (π r²).
// Diverges like 1/r² near the element: use the exact form when r is not ≫ √s.
double differentialAreaToSmallFacet(const Vec3d& p, const Vec3d& n, const Vec3d& centroid, const Vec3d& facetNormal,
                                    double area);

}  // namespace plenoscene
