// The coordinate reference system a scene states for its geo-reference ("EPSG:32631", a WKT
// or a PROJ string), resolved by GDAL/PROJ from the local PROJ database, without network or
// file access, and written into image headers as OGC WKT 2 (ISO 19162:2019).
#pragma once

#include <string>

namespace plenoscene {

// Throws InputError naming the crs and GDAL's reason when GDAL/PROJ does not know it.
std::string crsAsWkt(const std::string& crs);

// The meridian convergence at a place: the bearing of the CRS's grid north, in degrees
// clockwise from true north (a direction of true bearing β has grid bearing β − γ), from
// the CRS's own projection (a point 10 m north of the place, transformed by GDAL/PROJ). 0 for
// a geographic CRS. About Δλ·sin φ on a transverse Mercator projection: up to 2.1° at the
// edge of a UTM zone at 45° N. Throws InputError as crsAsWkt does.
double meridianConvergence_deg(const std::string& crs, double latitude_deg, double longitude_deg);

}  // namespace plenoscene
