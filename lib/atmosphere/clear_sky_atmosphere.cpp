#include "atmosphere/clear_sky_atmosphere.h"

#include "atmosphere/builtin_tables.h"
#include "atmosphere/cie_sky.h"
#include "atmosphere/solar_geometry.h"
#include "core/error.h"
#include "core/quadrature.h"
#include "core/tabulated_spectrum.h"
#include "core/units.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>

namespace plenoscene {
namespace {

double interpolate(const std::vector<double>& x, const std::vector<double>& y, double at, double outside) {
  if (at < x.front() || at > x.back()) return outside;
  const auto upper = std::upper_bound(x.begin(), x.end(), at);
  if (upper == x.end()) return y.back();
  const std::size_t i = static_cast<std::size_t>(upper - x.begin()) - 1;
  return y[i] + (at - x[i]) / (x[i + 1] - x[i]) * (y[i + 1] - y[i]);
}

// Nodes and weights of a channel's response: its centre, or the Gaussian over ±3σ with
// 4-point Gauss–Legendre on pieces of at most 2 nm.
std::vector<std::pair<double, double>> responseNodes(const SpectralChannel& ch) {
  if (ch.fwhm_nm <= 0) return {{ch.centre_nm, 1.0}};
  const double sigma = ch.fwhm_nm / (2 * std::sqrt(2 * std::log(2.0)));
  const double from = ch.centre_nm - 3 * sigma, to = ch.centre_nm + 3 * sigma;
  const int pieces = std::max(1, static_cast<int>(std::ceil((to - from) / 2.0)));
  std::vector<std::pair<double, double>> nodes;
  double total = 0;
  for (int i = 0; i < pieces; ++i) {
    const Quadrature1D q = makeQuadrature(QuadratureRule::GaussLegendre, 4, from + (to - from) * i / pieces,
                                          from + (to - from) * (i + 1) / pieces);
    for (std::size_t k = 0; k < q.nodes.size(); ++k) {
      const double w = q.weights[k] * std::exp(-0.5 * std::pow((q.nodes[k] - ch.centre_nm) / sigma, 2));
      nodes.push_back({q.nodes[k], w});
      total += w;
    }
  }
  for (auto& n : nodes) n.second /= total;
  return nodes;
}

}  // namespace

ClearSkyAtmosphere::ClearSkyAtmosphere(const ClearSkyParameters& parameters, const SpectralGrid& grid, const Sun& sun)
    : p_(parameters), sun_(sun), slant_(parameters.profiles),
      distanceFactor_(parameters.dayOfYear > 0 ? earthSunDistanceFactor(parameters.dayOfYear) : 1.0) {
  const bool g173 = p_.solarSpectrum == "astm_g173";
  const TabulatedSpectrum solar(g173 ? "ASTM G173 extraterrestrial spectrum"
                                     : "Gueymard (2004) extraterrestrial spectrum",
                                g173 ? builtin::kAstmG173_wavelength_nm : builtin::kGueymard2004_wavelength_nm,
                                g173 ? builtin::kAstmG173_E0 : builtin::kGueymard2004_E0);
  for (std::size_t c = 0; c < grid.size(); ++c) {
    std::vector<SpectralNode> channel;
    for (const auto& [wavelength, weight] : responseNodes(grid[c])) {
      if (wavelength < kMinWavelength_nm - 1e-9 || wavelength > kMaxWavelength_nm + 1e-9) {
        throw InputError(fmt::format(
            "channel {} nm (FWHM {} nm) reaches {:.4g} nm: the clear-sky model covers {}..{} nm (SPCTRAL2 tables)",
            grid[c].centre_nm, grid[c].fwhm_nm, wavelength, kMinWavelength_nm, kMaxWavelength_nm));
      }
      channel.push_back({weight, solar.at(wavelength) * distanceFactor_, coefficientsAt(wavelength)});
      const clearsky::SpectralCoefficients& k = channel.back().k;
      bandForms_ = bandForms_ || (k.aw > 0 && p_.column.water_cm > 0) || (k.au > 0 && p_.column.pressureRatio > 0);
    }
    nodes_.push_back(std::move(channel));
  }
  // E0 averaged exactly over the piecewise-linear table, as for every other table (§4).
  E0_ = solar.sampledOn(grid);
  for (double& e : E0_) e *= distanceFactor_;
  Ed_.assign(grid.size(), 0.0);
  for (std::size_t c = 0; c < grid.size(); ++c) {
    for (const SpectralNode& n : nodes_[c]) {
      Ed_[c] += n.weight * n.E0 * clearsky::diffuseHorizontalPerE0(n.k, p_.column, sun_.zenith_rad);
    }
  }
  sky_ = makeCieSky(cieSkyType(p_.cieType), sun_, Ed_, radiansFromDegrees(p_.skyZenithStep_deg),
                    radiansFromDegrees(p_.skyAzimuthStep_deg));
}

clearsky::SpectralCoefficients ClearSkyAtmosphere::coefficientsAt(double wavelength_nm) const {
  clearsky::SpectralCoefficients k;
  k.wavelength_nm = wavelength_nm;
  const double l = wavelength_nm * 1e-3;
  k.tau_rayleigh = clearsky::rayleighOpticalDepth(wavelength_nm, p_.surfacePressure_hPa, p_.latitude_deg, p_.co2_ppm);
  k.tau_aerosol = p_.tau500 * std::pow(l / 0.5, -p_.alpha);
  k.ssa_aerosol = p_.ssa400 * std::exp(-0.095 * std::pow(std::log(l / 0.4), 2));  // (3-16)
  k.k_ozone = interpolate(builtin::kBogumilO3_wavelength_nm, builtin::kBogumilO3_k_per_atm_cm, wavelength_nm, 0.0);
  k.aw = interpolate(builtin::kSpctral2_wavelength_nm, builtin::kSpctral2_aw, wavelength_nm, 0.0);
  k.au = interpolate(builtin::kSpctral2_wavelength_nm, builtin::kSpctral2_au, wavelength_nm, 0.0);
  return k;
}

std::vector<double> ClearSkyAtmosphere::directTransmittance(double sunZenith_rad) const {
  std::vector<double> tau(nodes_.size(), 0.0);
  for (std::size_t c = 0; c < nodes_.size(); ++c) {
    for (const SpectralNode& n : nodes_[c])
      tau[c] += n.weight * clearsky::directTransmittance(n.k, p_.column, sunZenith_rad);
  }
  return tau;
}

double ClearSkyAtmosphere::gasTransmittance(const clearsky::SpectralCoefficients& k, const Columns& c) const {
  return std::exp(-(k.tau_rayleigh * c.air + k.tau_aerosol * c.aerosol)) *
         clearsky::waterTransmittance(k, p_.column, c.water) * clearsky::ozoneTransmittance(k, p_.column, c.ozone) *
         clearsky::mixedGasTransmittance(k, p_.column, c.air);
}

// (14) τu by Beer–Lambert (band forms for water and mixed gases), L_path by single scattering:
// L_path = ∫ E0 T_sun(s) [σR(s) P_R(Θ) + ω σa(s) P_HG(Θ)] / 4π · T(s → sensor) ds.
PathTerms ClearSkyAtmosphere::integratePath(const Vec3d& surface, const Vec3d& sensor, const PathSpacing& spacing,
                                            const SunwardColumns* sunward, SunwardAt sunwardAt) const {
  PathTerms terms;
  terms.transmittance.assign(nodes_.size(), 1.0);
  terms.radiance.assign(nodes_.size(), 0.0);
  const Vec3d along = sensor - surface;
  const double length = along.length();
  if (!(length > 0)) return terms;
  const Vec3d u = along / length;
  const Columns total = slant_.columns(surface, u, length, nullptr, spacing);
  for (std::size_t c = 0; c < nodes_.size(); ++c) {
    double tau = 0;
    for (const SpectralNode& n : nodes_[c]) tau += n.weight * gasTransmittance(n.k, total);
    terms.transmittance[c] = tau;
  }
  if (sun_.zenith_rad >= kPi / 2) return terms;  // no twilight: no single scattering of sunlight
  const Vec3d toSun = sun_.towardSun();
  const double cosTheta = -(toSun ^ u);  // scattering angle between the sun's beam and the path toward the sensor
  const double P_R = clearsky::rayleighPhase(cosTheta);
  const double P_HG = clearsky::henyeyGreensteinPhase(cosTheta, p_.column.asymmetry);
  for (const SlantPath::Node& node : slant_.quadrature(surface, u, length, spacing)) {
    const Vec3d x = surface + u * node.s_m;
    const double altitude = slant_.altitude_m(x);
    const Vec3d sunwardFrom =
        sunwardAt == SunwardAt::Node ? x : Vec3d(0, 0, altitude - p_.profiles.surfaceAltitude_m);
    Columns toward;
    if (!sunward || !sunward->at(sunwardFrom, toward)) {
      bool blocked = false;
      toward = slant_.columns(sunwardFrom, toSun, std::numeric_limits<double>::infinity(), &blocked);
      if (blocked) continue;
    }
    const Columns density = slant_.density(altitude);
    Columns remaining = total;
    remaining.air -= node.fromStart.air, remaining.aerosol -= node.fromStart.aerosol;
    remaining.water -= node.fromStart.water, remaining.ozone -= node.fromStart.ozone;
    remaining.air = std::max(0.0, remaining.air), remaining.aerosol = std::max(0.0, remaining.aerosol);
    remaining.water = std::max(0.0, remaining.water), remaining.ozone = std::max(0.0, remaining.ozone);
    for (std::size_t c = 0; c < nodes_.size(); ++c) {
      double L = 0;
      for (const SpectralNode& n : nodes_[c]) {
        const double source =
            n.k.tau_rayleigh * density.air * P_R + n.k.ssa_aerosol * n.k.tau_aerosol * density.aerosol * P_HG;
        L += n.weight * n.E0 * source / (4 * kPi) * gasTransmittance(n.k, toward) * gasTransmittance(n.k, remaining);
      }
      terms.radiance[c] += node.weight_m * L;
    }
  }
  return terms;
}

const SunwardColumns& ClearSkyAtmosphere::sunward() const {
  std::call_once(sunwardBuilt_, [this] { sunward_ = std::make_unique<SunwardColumns>(slant_, sun_.towardSun()); });
  return *sunward_;
}

PathTerms ClearSkyAtmosphere::path(const Vec3d& surface, const Vec3d& sensor) const {
  const SunwardColumns& table = sunward();
  if (table.empty()) return pathByNestedIntegrals(surface, sensor);
  return integratePath(surface, sensor, bandForms_ ? kFineSpacing : kCoarseSpacing, &table);
}

PathTerms ClearSkyAtmosphere::pathByNestedIntegrals(const Vec3d& surface, const Vec3d& sensor) const {
  return integratePath(surface, sensor, kFineSpacing, nullptr);
}

std::vector<double> ClearSkyAtmosphere::scatteredFromAbove(const Vec3d& point, const Vec3d& towardSky) const {
  // Single scattering above 25 scale heights of air or aerosol is below e⁻²⁵ of the column's,
  // and the sun-ward table reaches 30 (sunward_columns.h).
  const VerticalProfiles& v = slant_.profiles();
  const double highest =
      std::min(slant_.top_m(), v.surfaceAltitude_m + 25 * std::max(v.airScaleHeight_m, v.aerosolScaleHeight_m));
  const double toTop = slant_.distanceToAltitude_m(point, towardSky, highest);
  if (!(toTop > 0)) return std::vector<double>(nodes_.size(), 0.0);
  const SunwardColumns& table = sunward();
  return integratePath(point + towardSky * toTop, point, bandForms_ ? kCoarseSpacing : kSkyShareSpacing,
                       table.empty() ? nullptr : &table, SunwardAt::NodeAltitude)
      .radiance;
}

// Above the origin, where the sky's directions are measured: the atmosphere is horizontally
// uniform, and a ray going up there never meets the ground sphere.
std::vector<double> ClearSkyAtmosphere::skyShareAbove(const Vec3d& sensor, const Vec3d& towardSky) const {
  std::vector<double> share(nodes_.size(), 0.0);
  if (!(towardSky.z > 0)) return share;
  const std::vector<double> above = scatteredFromAbove(Vec3d(0, 0, sensor.z), towardSky);
  const std::vector<double> fromGround = scatteredFromAbove(Vec3d(0, 0, 0), towardSky);
  for (std::size_t c = 0; c < share.size(); ++c) {
    const double ratio = above[c] / fromGround[c];
    // No single scattering (the sun below the horizon): no sky to share.
    share[c] = fromGround[c] > 0 && std::isfinite(ratio) ? ratio : 1.0;
  }
  return share;
}

std::string ClearSkyAtmosphere::description() const {
  return fmt::format(
      "clear_sky: E0 {} x Earth-Sun factor {:.5f}{}; tau_d SPCTRAL2 (Bird & Riordan 1986) with Bodhaine et al. 1999 "
      "Rayleigh (p = {:.2f} hPa), Kasten-Young 1989 air mass; profile {}, water vapour {:.3g} cm, ozone {:.4g} DU; "
      "aerosol {} tau500 = {:.4g} ({}), alpha = {:.3g}, omega400 = {:.3g}, g = {:.3g}; ground albedo {:.3g}; "
      "sky: SPCTRAL2 diffuse on CIE standard general sky type {}; tau_u and L_path: single scattering along the path "
      "(scale heights air {:.0f} m, aerosol {:.0f} m, water {:.0f} m; surface altitude {:.0f} m); sky above a sensor: "
      "the share of single scattering from above it",
      p_.solarSpectrum == "astm_g173" ? "ASTM G173-03" : "Gueymard 2004", distanceFactor_,
      p_.dayOfYear > 0 ? fmt::format(" (day {})", p_.dayOfYear) : std::string(" (mean distance)"),
      p_.surfacePressure_hPa, p_.profile, p_.column.water_cm, p_.column.ozone_atm_cm * 1000, p_.aerosolType, p_.tau500,
      p_.aerosolSource, p_.alpha, p_.ssa400, p_.column.asymmetry, p_.column.groundAlbedo, p_.cieType,
      p_.profiles.airScaleHeight_m, p_.profiles.aerosolScaleHeight_m, p_.profiles.waterScaleHeight_m,
      p_.profiles.surfaceAltitude_m);
}

}  // namespace plenoscene
