#include "atmosphere/libradtran_output.h"

#include "core/error.h"
#include "io/file_source.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

namespace plenoscene {
namespace {

struct Line {
  int number;
  std::vector<double> values;
};

}  // namespace

std::vector<LibradtranSpectrum> readLibradtranOutput(const std::string& path) {
  return parseLibradtranOutput(readTextFile(path, "uvspec output"), path);
}

std::vector<LibradtranSpectrum> parseLibradtranOutput(const std::string& contents, const std::string& path) {
  std::istringstream in(contents);
  std::vector<Line> lines;
  std::string text;
  int number = 0;
  while (std::getline(in, text)) {
    ++number;
    const auto first = text.find_first_not_of(" \t\r");
    if (first == std::string::npos || text[first] == '#') continue;
    std::istringstream ss(text);
    Line line{number, {}};
    std::string token;
    while (ss >> token) {
      try {
        std::size_t used = 0;
        line.values.push_back(std::stod(token, &used));
        if (used != token.size() || !std::isfinite(line.values.back())) throw std::invalid_argument(token);
      } catch (const std::exception&) {
        throw InputError(
            fmt::format("{}:{}: expected finite numbers (uvspec output), got \"{}\"", path, number, token));
      }
    }
    lines.push_back(std::move(line));
  }
  std::vector<LibradtranSpectrum> spectra;
  const auto bad = [&](const Line& l, const std::string& what) {
    throw InputError(fmt::format("{}:{}: {} (uvspec layouts: docs/atmosphere.md §5.5)", path, l.number, what));
  };
  for (std::size_t i = 0; i < lines.size();) {
    const Line& l = lines[i];
    const std::size_t n = l.values.size();
    LibradtranSpectrum s;
    if (n < 5 || !(l.values[0] > 1)) bad(l, fmt::format("expected a wavelength line, got {} values", n));
    s.wavelength_nm = l.values[0];
    s.edir = l.values[1], s.edn = l.values[2], s.eup = l.values[3];
    // The solvers' round-off can leave −1e-12 where an irradiance is zero; anything more
    // negative is not an irradiance.
    const double slack = -1e-6 * std::max({std::abs(s.edir), std::abs(s.edn), std::abs(s.eup)});
    for (const auto& [name, value] : {std::pair{"edir", s.edir}, {"edn", s.edn}, {"eup", s.eup}}) {
      if (value < slack) bad(l, fmt::format("{} = {:g}: expected an irradiance >= 0", name, value));
    }
    if (!spectra.empty() && s.wavelength_nm <= spectra.back().wavelength_nm) bad(l, "wavelengths must increase");
    ++i;
    if (n > 7) {  // umu only: pairs after the 7 irradiance columns
      if ((n - 7) % 2 != 0) bad(l, fmt::format("{} values: expected 7 + 2 per umu", n));
      for (std::size_t k = 7; k < n; k += 2) {
        s.umu.push_back(l.values[k]);
        s.u0u.push_back(l.values[k + 1]);
      }
    } else if (n == 7 && i + 1 < lines.size()) {
      // A radiance block: a phi line, then lines of 2 + phi-count values starting with umu in [-1, 1].
      const Line& phi = lines[i];
      const std::size_t m = phi.values.size();
      const Line& next = lines[i + 1];
      if (next.values.size() == m + 2 && next.values[0] >= -1 && next.values[0] <= 1) {
        s.phi_deg = phi.values;
        ++i;
        while (i < lines.size() && lines[i].values.size() == m + 2 && lines[i].values[0] >= -1 &&
               lines[i].values[0] <= 1) {
          s.umu.push_back(lines[i].values[0]);
          s.u0u.push_back(lines[i].values[1]);
          s.uu.emplace_back(lines[i].values.begin() + 2, lines[i].values.end());
          ++i;
        }
      }
    } else if (n != 5 && n != 7) {
      bad(l, fmt::format("{} values: expected 5 (twostr) or 7 (disort) irradiance columns", n));
    }
    spectra.push_back(std::move(s));
  }
  if (spectra.empty()) throw InputError(fmt::format("{}: no uvspec output lines", path));
  return spectra;
}

}  // namespace plenoscene
