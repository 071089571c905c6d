// Where the sun is and how far: the sun's position from date, time (UTC) and location
// (NOAA solar calculator equations, after Meeus 1998, "Astronomical Algorithms", ch. 25),
// and the Earth–Sun distance factor (Spencer 1971).
//
// Accuracy: the NOAA equations give the geocentric apparent position to about 0.01° for
// years 1800–2100 (tests/sun_position_test.cpp: 0.005° in zenith against the SPA paper's
// example, Reda & Andreas 2004). The zenith returned is the true (geometric) one: no
// refraction (which lifts the sun by 0.57° at the horizon, 0.02° at 40° elevation).
#pragma once

#include "atmosphere/sun.h"

#include <string>

namespace plenoscene {

struct UtcTime {
  int year = 2000, month = 1, day = 1;
  double hours = 0;  // decimal hours of the day, UTC
};

// Parses "YYYY-MM-DDThh:mm[:ss[.fff]][Z]" (UTC); throws InputError naming `where`.
UtcTime parseUtcTime(const std::string& text, const std::string& where);

int dayOfYear(const UtcTime& t);  // 1 … 366

// (r0/r)², Spencer (1971), Search 2(5):172: E0 at the date = E0 at 1 AU times this factor.
double earthSunDistanceFactor(int dayOfYear);

// Sun zenith and azimuth in the world frame (azimuth from East counter-clockwise, i.e.
// 90° − compass azimuth). Longitude positive East.
Sun sunPosition(const UtcTime& t, double latitude_deg, double longitude_deg);

}  // namespace plenoscene
