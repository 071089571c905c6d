#include "atmosphere/atmosphere_summary.h"

#include "core/quadrature.h"
#include "core/units.h"
#include "io/atomic_file.h"
#include "io/colormap.h"
#include "io/png_writer.h"

#include <cairo.h>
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

struct Surface {
  cairo_surface_t* surface;
  cairo_t* cr;
  int width, height;
  Surface(int w, int h) : surface(cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h)), cr(cairo_create(surface)), width(w), height(h) {
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
  }
  ~Surface() {
    cairo_destroy(cr);
    cairo_surface_destroy(surface);
  }
  void write(const std::string& path) {
    cairo_surface_flush(surface);
    writePngRgb24(path, width, height, cairo_image_surface_get_data(surface), cairo_image_surface_get_stride(surface));
  }
};

void text(cairo_t* cr, double x, double y, const std::string& s, double size = 12) {
  cairo_set_font_size(cr, size);
  cairo_move_to(cr, x, y);
  cairo_show_text(cr, s.c_str());
}

// One panel: curves over wavelength on linear axes, with a legend.
void plotPanel(cairo_t* cr, double x0, double y0, double w, double h, const std::vector<double>& x,
               const std::vector<std::pair<std::string, std::vector<double>>>& curves, const std::string& yLabel) {
  static const double colours[][3] = {{0.12, 0.47, 0.71}, {1.0, 0.5, 0.05}, {0.17, 0.63, 0.17}, {0.84, 0.15, 0.16}, {0.58, 0.4, 0.74}};
  double xmin = x.front(), xmax = x.back(), ymax = 0;
  for (const auto& c : curves) {
    for (double v : c.second) ymax = std::max(ymax, v);
  }
  if (xmax <= xmin) xmin -= 10, xmax += 10;
  if (!(ymax > 0)) ymax = 1;
  ymax *= 1.05;
  const auto X = [&](double v) { return x0 + (v - xmin) / (xmax - xmin) * w; };
  const auto Y = [&](double v) { return y0 + h - v / ymax * h; };
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1);
  cairo_rectangle(cr, x0, y0, w, h);
  cairo_stroke(cr);
  for (int t = 0; t <= 4; ++t) {
    const double xv = xmin + (xmax - xmin) * t / 4, yv = ymax * t / 4;
    text(cr, X(xv) - 15, y0 + h + 15, fmt::format("{:.0f}", xv), 10);
    text(cr, x0 - 55, Y(yv) + 4, fmt::format("{:.3g}", yv), 10);
  }
  text(cr, x0 + w / 2 - 40, y0 + h + 30, "wavelength (nm)");
  text(cr, x0, y0 - 6, yLabel);
  for (std::size_t k = 0; k < curves.size(); ++k) {
    const double* rgb = colours[k % 5];
    cairo_set_source_rgb(cr, rgb[0], rgb[1], rgb[2]);
    cairo_set_line_width(cr, 1.6);
    const auto& v = curves[k].second;
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (i == 0) cairo_move_to(cr, X(x[i]), Y(v[i]));
      else cairo_line_to(cr, X(x[i]), Y(v[i]));
    }
    if (v.size() > 1) cairo_stroke(cr);
    for (std::size_t i = 0; i < v.size() && v.size() <= 40; ++i) {
      cairo_arc(cr, X(x[i]), Y(v[i]), 2.5, 0, 2 * kPi);
      cairo_fill(cr);
    }
    cairo_rectangle(cr, x0 + w - 190, y0 + 10 + 16 * k, 14, 3);
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    text(cr, x0 + w - 170, y0 + 15 + 16 * k, curves[k].first, 11);
  }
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
                                                const Vec3d& surface, const Vec3d& sensor, const std::string& directory) {
  std::filesystem::create_directories(directory);
  const std::vector<AtmosphereSummaryRow> rows = summariseAtmosphere(atmosphere, grid, sun, surface, sensor);
  std::vector<std::string> written;

  std::string csv = fmt::format(
      "# plenoscene atmosphere: {}\n# sun zenith {:.6g} deg, azimuth {:.6g} deg (from East counter-clockwise)\n"
      "# path from surface ({:.6g}, {:.6g}, {:.6g}) m to sensor ({:.6g}, {:.6g}, {:.6g}) m (world frame)\n"
      "# irradiances W m-2 nm-1, L_path W m-2 sr-1 nm-1; diffuse_horizontal integrates the sky radiance (Gauss 48 x 192)\n"
      "wavelength_nm,fwhm_nm,E0_W_m2_nm,tau_d,direct_normal_W_m2_nm,direct_horizontal_W_m2_nm,diffuse_horizontal_W_m2_nm,"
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

  std::string sky = "# sky radiance Ls, W m-2 sr-1 nm-1, world zenith and azimuth (from East counter-clockwise)\nzenith_deg,azimuth_deg";
  for (std::size_t c = 0; c < grid.size(); ++c) sky += ",L_" + grid.label(c);
  sky += "\n";
  for (int iz = 0; iz <= 18; ++iz) {
    for (int ia = 0; ia < 36; ++ia) {
      const double z = std::min(5.0 * iz, 89.999);
      const std::vector<double> L = atmosphere.sky().radiance(directionFromAngles(radiansFromDegrees(z), radiansFromDegrees(10.0 * ia)));
      sky += fmt::format("{},{}", 5 * iz, 10 * ia);
      for (double v : L) sky += fmt::format(",{:.8g}", v);
      sky += "\n";
    }
  }
  const std::string skyPath = (std::filesystem::path(directory) / "sky_radiance.csv").string();
  writeTextFileAtomically(skyPath, sky);
  written.push_back(skyPath);

  {  // Spectra: irradiances above, transmittances and path radiance below.
    Surface s(900, 760);
    std::vector<double> x, e0, dn, dh, ed, td, tu, lp;
    for (const auto& r : rows) {
      x.push_back(r.wavelength_nm), e0.push_back(r.E0), dn.push_back(r.directNormal), dh.push_back(r.directHorizontal);
      ed.push_back(r.diffuseHorizontal), td.push_back(r.tau_d), tu.push_back(r.tau_u), lp.push_back(r.L_path);
    }
    cairo_set_source_rgb(s.cr, 0, 0, 0);
    text(s.cr, 20, 22, "plenoscene atmosphere: " + atmosphere.description().substr(0, 110), 11);
    plotPanel(s.cr, 80, 50, 780, 260, x, {{"E0", e0}, {"direct normal", dn}, {"direct horizontal", dh}, {"diffuse horizontal", ed}},
              "irradiance (W m-2 nm-1)");
    plotPanel(s.cr, 80, 370, 360, 300, x, {{"tau_d", td}, {"tau_u", tu}}, "transmittance");
    plotPanel(s.cr, 520, 370, 340, 300, x, {{"L_path", lp}}, "path radiance (W m-2 sr-1 nm-1)");
    const std::string path = (std::filesystem::path(directory) / "spectra.png").string();
    s.write(path);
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
    const int size = 480, radius = 200, cx = 240, cy = 250;
    Surface s(size + 100, size + 20);
    double Lmax = 0;
    std::vector<double> L(std::size_t(size) * size, -1.0);
    for (int py = 0; py < size; ++py) {
      for (int px = 0; px < size; ++px) {
        const double dx = (px - cx) / double(radius), dy = (cy - py) / double(radius);
        const double r = std::sqrt(dx * dx + dy * dy);
        if (r > 1) continue;
        // Equidistant polar projection: radius ∝ zenith angle; North up, East right.
        const double zenith = r * kPi / 2;
        const double value = atmosphere.sky().radiance(directionFromAngles(std::min(zenith, kPi / 2 - 1e-6), std::atan2(dy, dx)))[c];
        L[std::size_t(py) * size + px] = value;
        Lmax = std::max(Lmax, value);
      }
    }
    cairo_surface_flush(s.surface);
    unsigned char* data = cairo_image_surface_get_data(s.surface);
    const int stride = cairo_image_surface_get_stride(s.surface);
    for (int py = 0; py < size; ++py) {
      for (int px = 0; px < size; ++px) {
        const double v = L[std::size_t(py) * size + px];
        if (v < 0) continue;
        const auto rgb = viridis(Lmax > 0 ? v / Lmax : 0);
        auto* pixel = reinterpret_cast<std::uint32_t*>(data + py * stride) + px;
        *pixel = (std::uint32_t(rgb[0]) << 16) | (std::uint32_t(rgb[1]) << 8) | rgb[2];
      }
    }
    cairo_surface_mark_dirty(s.surface);
    cairo_set_source_rgb(s.cr, 0, 0, 0);
    text(s.cr, cx - 5, cy - radius - 8, "N");
    text(s.cr, cx + radius + 6, cy + 4, "E");
    text(s.cr, cx - 4, cy + radius + 16, "S");
    text(s.cr, cx - radius - 16, cy + 4, "W");
    text(s.cr, 10, 20, fmt::format("sky radiance at {}, max {:.4g} W m-2 sr-1 nm-1 (zenith at centre, horizon at rim)", grid.label(c), Lmax), 11);
    for (int k = 0; k < 200; ++k) {  // colour bar
      const auto rgb = viridis(k / 199.0);
      cairo_set_source_rgb(s.cr, rgb[0] / 255.0, rgb[1] / 255.0, rgb[2] / 255.0);
      cairo_rectangle(s.cr, size + 30, cy + 100 - k, 18, 1);
      cairo_fill(s.cr);
    }
    cairo_set_source_rgb(s.cr, 0, 0, 0);
    text(s.cr, size + 20, cy + 116, "0", 10);
    text(s.cr, size + 20, cy - 106, fmt::format("{:.3g}", Lmax), 10);
    if (sun.zenith_rad < kPi / 2) {  // the sun's position
      const double r = sun.zenith_rad / (kPi / 2) * radius;
      cairo_new_path(s.cr);
      cairo_arc(s.cr, cx + r * std::cos(sun.azimuth_rad), cy - r * std::sin(sun.azimuth_rad), 6, 0, 2 * kPi);
      cairo_set_source_rgb(s.cr, 1, 0.2, 0.1);
      cairo_set_line_width(s.cr, 2);
      cairo_stroke(s.cr);
    }
    const std::string path = (std::filesystem::path(directory) / ("sky_" + grid.label(c) + ".png")).string();
    s.write(path);
    written.push_back(path);
  }
  return written;
}

}  // namespace plenoscene
