// Reads a libRadtran uvspec output block (a phi line, then lines of umu, u0u and one radiance
// per phi; libRadtran's user guide, "output_user" and the umu/phi block) for the reflectance
// tests. Not a test file itself.
#pragma once

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace plenoscene::test {

struct UvspecBlock {
  std::vector<double> phi_deg;          // sensor azimuth minus solar azimuth (libRadtran)
  std::vector<double> umu;              // cosine of the view zenith (> 0: looking down)
  std::vector<std::vector<double>> uu;  // [umu][phi]
};

inline UvspecBlock readUvspecBlock(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line[0] != '#') lines.push_back(line);
  }
  UvspecBlock block;
  if (lines.size() < 3) return block;
  std::istringstream phis(lines[1]);
  for (double p; phis >> p;) block.phi_deg.push_back(p);
  for (std::size_t l = 2; l < lines.size(); ++l) {
    std::istringstream row(lines[l]);
    double umu, u0u;
    row >> umu >> u0u;
    std::vector<double> uu;
    for (double u; row >> u;) uu.push_back(u);
    block.umu.push_back(umu);
    block.uu.push_back(uu);
  }
  return block;
}

}  // namespace plenoscene::test
