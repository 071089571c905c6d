#include "atmosphere/atmosphere_summary.h"

#include "core/quadrature.h"
#include "core/units.h"
#include "io/atomic_file.h"
#include "io/colormap.h"
#include "io/plot.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>

namespace plenoscene {
namespace {

std::vector<double> diffuseHorizontal(const SkyRadiance& sky, std::size_t channels) {
  const Quadrature1D qz = makeQuadrature(QuadratureRule::GaussLegendre, 48, 0, kPi / 2);
  std::vector<double> E(channels, 0.0);
  const int na = 192;
  for (std::size_t i = 0; i < qz.nodes.size(); ++i) {
    for (int j = 0; j < na; ++j) {
      const double phi = 2 * kPi * (j + 0.5) / na;
      const std::vector<double> L = sky.radiance(directionFromAngles(qz.nodes[i], phi));
      const double w = qz.weights[i] * std::cos(qz.nodes[i]) * std::sin(qz.nodes[i]) * 2 * kPi / na;
      for (std::size_t c = 0; c < channels; ++c) E[c] += w * L[c];
    }
  }
  return E;
}

// The spectra: irradiances above; transmittances and path radiance below, against wavelength.
Figure spectraFigure(const Atmosphere& atmosphere, const Sun& sun, const std::vector<AtmosphereSummaryRow>& rows) {
  const std::string irradiance = unitText("W m-2 nm-1"), radiance = unitText("W m-2 sr-1 nm-1");
  const auto series = [&](std::string name, double AtmosphereSummaryRow::*value) {
    PlotSeries s{std::move(name), {}};
    for (const AtmosphereSummaryRow& r : rows) s.points.emplace_back(r.wavelength_nm, r.*value);
    return s;
  };
  const PlotAxis wavelength{"wavelength (nm)"};
  PlotPanel irradiances{"irradiance", wavelength, {"irradiance (" + irradiance + ")"}, {}, {}};
  irradiances.y.includeZero = true;
  irradiances.series = {series("E0, extraterrestrial", &AtmosphereSummaryRow::E0),
                        series("direct normal", &AtmosphereSummaryRow::directNormal),
                        series("direct horizontal", &AtmosphereSummaryRow::directHorizontal),
                        series("diffuse horizontal", &AtmosphereSummaryRow::diffuseHorizontal)};
  // Direct horizontal is direct normal × cos θs: the same curve with the sun at the zenith.
  // A wide solid line under a dashed one keeps both in sight.
  irradiances.series[1].lineWidth_px = 5;
  irradiances.series[2].dash = Dash::Dashed;
  const double zenith_deg = degreesFromRadians(sun.zenith_rad);
  irradiances.notes.push_back(fmt::format("direct horizontal = direct normal × cos θs (θs = {:.4g}°)", zenith_deg));

  PlotPanel transmittances{"transmittance", wavelength, {"transmittance (dimensionless)"}, {}, {}};
  transmittances.y.min = 0;
  transmittances.y.max = 1.05;
  transmittances.series = {series("τd, sun to ground", &AtmosphereSummaryRow::tau_d),
                           series("τu, surface to sensor", &AtmosphereSummaryRow::tau_u)};
  PlotPanel path{"path radiance", wavelength, {"L_path (" + radiance + ")"}, {}, {}};
  path.y.includeZero = true;
  path.series = {series("L_path, surface to sensor", &AtmosphereSummaryRow::L_path)};
  path.series[0].colour = paletteColour(4);
  return Figure{
      "plenoscene atmosphere: " + atmosphere.description(), 960, 900, {{irradiances}, {transmittances, path}}};
}

}  // namespace

std::vector<AtmosphereSummaryRow> summariseAtmosphere(const Atmosphere& atmosphere, const SpectralGrid& grid,
                                                      const Sun& sun, const Vec3d& surface, const Vec3d& sensor) {
  const std::vector<double>& E0 = atmosphere.extraterrestrialIrradiance();
  const std::vector<double> tau =
      sun.zenith_rad < kPi / 2 ? atmosphere.directTransmittance(sun.zenith_rad) : std::vector<double>(grid.size(), 0.0);
  const std::vector<double> Ed = diffuseHorizontal(atmosphere.sky(), grid.size());
  const PathTerms path = atmosphere.path(surface, sensor);
  const double cosZ = std::max(0.0, std::cos(sun.zenith_rad));
  std::vector<AtmosphereSummaryRow> rows;
  for (std::size_t c = 0; c < grid.size(); ++c) {
    rows.push_back({grid[c].centre_nm, grid[c].fwhm_nm, E0[c], tau[c], E0[c] * tau[c], E0[c] * tau[c] * cosZ, Ed[c],
                    path.transmittance[c], path.radiance[c]});
  }
  return rows;
}

std::vector<std::string> writeAtmosphereSummary(const Atmosphere& atmosphere, const SpectralGrid& grid, const Sun& sun,
                                                const Vec3d& surface, const Vec3d& sensor,
                                                const std::string& directory) {
  std::filesystem::create_directories(directory);
  const std::vector<AtmosphereSummaryRow> rows = summariseAtmosphere(atmosphere, grid, sun, surface, sensor);
  std::vector<std::string> written;

  std::string csv = fmt::format(
      "# plenoscene atmosphere: {}\n# sun zenith {:.6g} deg, azimuth {:.6g} deg (from East counter-clockwise)\n"
      "# path from surface ({:.6g}, {:.6g}, {:.6g}) m to sensor ({:.6g}, {:.6g}, {:.6g}) m (world frame)\n"
      "# irradiances W m-2 nm-1, L_path W m-2 sr-1 nm-1; diffuse_horizontal integrates the sky radiance (Gauss 48 x "
      "192)\n"
      "wavelength_nm,fwhm_nm,E0_W_m2_nm,tau_d,direct_normal_W_m2_nm,direct_horizontal_W_m2_nm,diffuse_horizontal_W_m2_"
      "nm,"
      "tau_u,L_path_W_m2_sr_nm\n",
      atmosphere.description(), degreesFromRadians(sun.zenith_rad), degreesFromRadians(sun.azimuth_rad), surface.x,
      surface.y, surface.z, sensor.x, sensor.y, sensor.z);
  for (const auto& r : rows) {
    csv += fmt::format("{:.6g},{:.6g},{:.8g},{:.8g},{:.8g},{:.8g},{:.8g},{:.8g},{:.8g}\n", r.wavelength_nm, r.fwhm_nm,
                       r.E0, r.tau_d, r.directNormal, r.directHorizontal, r.diffuseHorizontal, r.tau_u, r.L_path);
  }
  const std::string csvPath = (std::filesystem::path(directory) / "atmosphere.csv").string();
  writeTextFileAtomically(csvPath, csv);
  written.push_back(csvPath);

  std::string sky =
      "# sky radiance Ls, W m-2 sr-1 nm-1, world zenith and azimuth (from East "
      "counter-clockwise)\nzenith_deg,azimuth_deg";
  for (std::size_t c = 0; c < grid.size(); ++c) sky += ",L_" + grid.label(c);
  sky += "\n";
  for (int iz = 0; iz <= 18; ++iz) {
    for (int ia = 0; ia < 36; ++ia) {
      const double z = std::min(5.0 * iz, 89.999);
      const std::vector<double> L =
          atmosphere.sky().radiance(directionFromAngles(radiansFromDegrees(z), radiansFromDegrees(10.0 * ia)));
      sky += fmt::format("{},{}", 5 * iz, 10 * ia);
      for (double v : L) sky += fmt::format(",{:.8g}", v);
      sky += "\n";
    }
  }
  const std::string skyPath = (std::filesystem::path(directory) / "sky_radiance.csv").string();
  writeTextFileAtomically(skyPath, sky);
  written.push_back(skyPath);

  {
    const std::string path = (std::filesystem::path(directory) / "spectra.png").string();
    writeFigure(path, spectraFigure(atmosphere, sun, rows));
    written.push_back(path);
  }

  // The sky seen from below, per channel nearest 450, 550, 650 nm (or every channel if ≤ 3).
  std::vector<std::size_t> channels;
  if (grid.size() <= 3) {
    for (std::size_t c = 0; c < grid.size(); ++c) channels.push_back(c);
  } else {
    for (double target : {450.0, 550.0, 650.0}) {
      std::size_t best = 0;
      for (std::size_t c = 0; c < grid.size(); ++c) {
        if (std::abs(grid[c].centre_nm - target) < std::abs(grid[best].centre_nm - target)) best = c;
      }
      if (std::find(channels.begin(), channels.end(), best) == channels.end()) channels.push_back(best);
    }
  }
  for (std::size_t c : channels) {
    // Equidistant polar projection: radius ∝ zenith angle; North up, East right.
    const int size = 480, radius = 205, centre = size / 2;
    double Lmax = 0;
    std::vector<double> L(std::size_t(size) * size, -1.0);
    for (int py = 0; py < size; ++py) {
      for (int px = 0; px < size; ++px) {
        const double dx = (px + 0.5 - centre) / radius, dy = (centre - py - 0.5) / radius;
        const double r = std::sqrt(dx * dx + dy * dy);
        if (r > 1) continue;
        const double zenith = r * kPi / 2;
        const double value =
            atmosphere.sky().radiance(directionFromAngles(std::min(zenith, kPi / 2 - 1e-6), std::atan2(dy, dx)))[c];
        L[std::size_t(py) * size + px] = value;
        Lmax = std::max(Lmax, value);
      }
    }
    constexpr std::uint32_t kOutside = 0xFF000000u;
    std::vector<std::uint32_t> pixels(L.size(), kOutside);
    for (std::size_t p = 0; p < L.size(); ++p) {
      if (L[p] < 0) continue;
      const auto rgb = viridis(Lmax > 0 ? L[p] / Lmax : 0);
      pixels[p] = (std::uint32_t(rgb[0]) << 16) | (std::uint32_t(rgb[1]) << 8) | rgb[2];
    }
    const std::string unit = unitText("W m-2 sr-1 nm-1");
    const RasterFigure figure{fmt::format("Sky radiance at {}, seen from below", grid.label(c)),
                              {"zenith at the centre, horizon at the rim, North up, East right; the sun circled in red",
                               fmt::format("largest value {:.4g}{}{}", Lmax, kNoBreakSpace, unit)},
                              size,
                              size,
                              {{0, Lmax > 0 ? Lmax : 1, "Ls (" + unit + ")"}}};
    const RasterLayout layout = layoutRasterFigure(figure);
    Canvas canvas(layout.width, layout.height);
    const double x0 = layout.image.x0, y0 = layout.image.y0, cx = x0 + centre, cy = y0 + centre;
    canvas.pixels(int(x0), int(y0), size, size, pixels.data(), kOutside);
    const auto label = [&](const char* text, double x, double y) {
      const TextLayout t = fitText(text, kLabelText_px, 100);
      canvas.text(t, x, y - 0.5 * t.height, Align::Centre);
    };
    label("N", cx, cy - radius - 14);
    label("S", cx, cy + radius + 14);
    label("E", cx + radius + 14, cy);
    label("W", cx - radius - 14, cy);
    if (sun.zenith_rad < kPi / 2) {
      const double r = sun.zenith_rad / (kPi / 2) * radius;
      canvas.circle(cx + r * std::cos(sun.azimuth_rad), cy - r * std::sin(sun.azimuth_rad), 7, {1, 0.2, 0.1}, 2.5);
    }
    drawRasterFrame(canvas, figure, layout);
    const std::string path = (std::filesystem::path(directory) / ("sky_" + grid.label(c) + ".png")).string();
    canvas.writePng(path);
    written.push_back(path);
  }
  return written;
}

}  // namespace plenoscene
