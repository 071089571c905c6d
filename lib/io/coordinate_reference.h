// The coordinate reference system a scene states for its geo-reference ("EPSG:32631", a WKT
// or a PROJ string), resolved by GDAL/PROJ from the local PROJ database, without network or
// file access, and written into image headers as OGC WKT 2 (ISO 19162:2019).
#pragma once

#include <string>

namespace plenoscene {

// Throws InputError naming the crs and GDAL's reason when GDAL/PROJ does not know it.
std::string crsAsWkt(const std::string& crs);

}  // namespace plenoscene
