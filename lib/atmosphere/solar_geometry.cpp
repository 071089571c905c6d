#include "atmosphere/solar_geometry.h"

#include "core/error.h"
#include "core/units.h"

#include <fmt/format.h>

#include <cmath>
#include <cstdio>

namespace plenoscene {
namespace {

bool isLeap(int y) { return (y % 4 == 0 && y % 100 != 0) || y % 400 == 0; }

int daysInMonth(int y, int m) {
  static const int days[] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  return m == 2 && isLeap(y) ? 29 : days[m - 1];
}

// Julian day of a Gregorian calendar date at 0 h UT (Meeus 1998, eq. 7.1).
double julianDay(int year, int month, int day) {
  if (month <= 2) {
    year -= 1;
    month += 12;
  }
  const int a = year / 100;
  const int b = 2 - a + a / 4;
  return std::floor(365.25 * (year + 4716)) + std::floor(30.6001 * (month + 1)) + day + b - 1524.5;
}

double sinDeg(double d) { return std::sin(radiansFromDegrees(d)); }
double cosDeg(double d) { return std::cos(radiansFromDegrees(d)); }

}  // namespace

UtcTime parseUtcTime(const std::string& text, const std::string& where) {
  UtcTime t;
  int hour = 0, minute = 0, consumed = 0;
  double second = 0;
  const auto bad = [&]() {
    throw InputError(fmt::format("{}: expected a UTC time \"YYYY-MM-DDThh:mm[:ss][Z]\", got \"{}\"", where, text));
  };
  if (std::sscanf(text.c_str(), "%4d-%2d-%2dT%2d:%2d%n", &t.year, &t.month, &t.day, &hour, &minute, &consumed) != 5) {
    bad();
  }
  std::string rest = text.substr(static_cast<std::size_t>(consumed));
  if (!rest.empty() && rest[0] == ':') {
    int n = 0;
    if (std::sscanf(rest.c_str(), ":%lf%n", &second, &n) != 1) bad();
    rest = rest.substr(static_cast<std::size_t>(n));
  }
  if (rest == "Z") rest.clear();
  if (!rest.empty()) bad();
  if (t.month < 1 || t.month > 12 || t.day < 1 || t.day > daysInMonth(t.year, t.month) || hour < 0 || hour > 23 ||
      minute < 0 || minute > 59 || second < 0 || second >= 61) {
    bad();
  }
  t.hours = hour + minute / 60.0 + second / 3600.0;
  return t;
}

int dayOfYear(const UtcTime& t) {
  int doy = t.day;
  for (int m = 1; m < t.month; ++m) doy += daysInMonth(t.year, m);
  return doy;
}

double earthSunDistanceFactor(int doy) {
  const double B = 2 * kPi * (doy - 1) / 365.0;
  return 1.00011 + 0.034221 * std::cos(B) + 0.00128 * std::sin(B) + 0.000719 * std::cos(2 * B) +
         0.000077 * std::sin(2 * B);
}

Sun sunPosition(const UtcTime& t, double latitude_deg, double longitude_deg) {
  // NOAA solar calculator (Meeus 1998, ch. 25, low accuracy): T in Julian centuries of UT
  // (ΔT = TT − UT, about a minute, shifts the sun by < 0.001°).
  const double jd = julianDay(t.year, t.month, t.day) + t.hours / 24.0;
  const double T = (jd - 2451545.0) / 36525.0;
  const double L0 = std::fmod(280.46646 + T * (36000.76983 + 0.0003032 * T), 360.0);  // mean longitude
  const double M = 357.52911 + T * (35999.05029 - 0.0001537 * T);                     // mean anomaly
  const double e = 0.016708634 - T * (0.000042037 + 0.0000001267 * T);                // orbit eccentricity
  const double C = sinDeg(M) * (1.914602 - T * (0.004817 + 0.000014 * T)) + sinDeg(2 * M) * (0.019993 - 0.000101 * T) +
                   sinDeg(3 * M) * 0.000289;  // equation of the centre
  const double omega = 125.04 - 1934.136 * T;
  const double lambda = L0 + C - 0.00569 - 0.00478 * sinDeg(omega);  // apparent longitude
  const double eps0 = 23 + (26 + (21.448 - T * (46.815 + T * (0.00059 - T * 0.001813))) / 60) / 60;
  const double eps = eps0 + 0.00256 * cosDeg(omega);  // corrected obliquity
  const double declination = std::asin(sinDeg(eps) * sinDeg(lambda));
  const double y = std::pow(std::tan(radiansFromDegrees(eps / 2)), 2);
  const double eqTime_min =
      4 * degreesFromRadians(y * sinDeg(2 * L0) - 2 * e * sinDeg(M) + 4 * e * y * sinDeg(M) * cosDeg(2 * L0) -
                             0.5 * y * y * sinDeg(4 * L0) - 1.25 * e * e * sinDeg(2 * M));
  const double trueSolarTime_min = t.hours * 60 + eqTime_min + 4 * longitude_deg;
  const double hourAngle = radiansFromDegrees(trueSolarTime_min / 4 - 180);
  const double lat = radiansFromDegrees(latitude_deg);
  // Toward the sun in local East, North, Up.
  const double east = -std::cos(declination) * std::sin(hourAngle);
  const double north =
      std::cos(lat) * std::sin(declination) - std::sin(lat) * std::cos(declination) * std::cos(hourAngle);
  const double up = std::sin(lat) * std::sin(declination) + std::cos(lat) * std::cos(declination) * std::cos(hourAngle);
  Sun sun;
  sun.zenith_rad = std::acos(std::max(-1.0, std::min(1.0, up)));
  sun.azimuth_rad = std::atan2(north, east);
  if (sun.azimuth_rad < 0) sun.azimuth_rad += 2 * kPi;
  return sun;
}

}  // namespace plenoscene
