#include "reflectance/rpv.h"

#include "reflectance/material_reader.h"

#include <fmt/format.h>

#include <cmath>
#include <map>

namespace plenoscene {

Rpv::Rpv(std::vector<RpvParameters> perChannel)
    : DirectionalModel(perChannel.size()), parameters_(std::move(perChannel)) {
  tabulate();
}

namespace {

// The factors of formula (7) for RPV: M and F depend on k and Θ only, G on the geometry.
struct RpvFactors {
  double minnaert, henyeyGreenstein, G;
};

RpvFactors rpvFactors(const BrfGeometry& g, double k, double theta) {
  const double minnaert = std::pow(g.cos_in * g.cos_out * (g.cos_in + g.cos_out), k - 1);
  const double cosPhase = g.cos_in * g.cos_out + g.sin_in * g.sin_out * g.cos_phi;
  const double henyeyGreenstein = (1 - theta * theta) / std::pow(1 + 2 * theta * cosPhase + theta * theta, 1.5);
  const double tanIn = g.sin_in / g.cos_in, tanOut = g.sin_out / g.cos_out;
  const double G = std::sqrt(std::max(0.0, tanIn * tanIn + tanOut * tanOut - 2 * tanIn * tanOut * g.cos_phi));
  return {minnaert, henyeyGreenstein, G};
}

// ρ ≥ 0 at every geometry (M > 0, F > 0 for |Θ| < 1, 1 + (1 − ρ_c)/(1 + G) > 0 for ρ_c < 2),
// so the clip at 0 never acts and ρ is linear in ρ0 and ρ0(1 − ρ_c).
bool neverNegative(const RpvParameters& p) { return p.rho0 >= 0 && std::abs(p.theta) < 1 && p.rho_c < 2; }

}  // namespace

// Formula (7) for the RPV model (Rahman et al. 1993, eqs 4–7; ρ_c as in DISORT 3).
double Rpv::evaluate(const BrfGeometry& g, std::size_t channel) const {
  const RpvParameters& p = parameters_[channel];
  const RpvFactors f = rpvFactors(g, p.k, p.theta);
  const double hotSpot = 1 + (1 - p.rho_c) / (1 + f.G);
  return p.rho0 * f.minnaert * f.henyeyGreenstein * hotSpot;
}

std::vector<double> Rpv::parameterKey(std::size_t c) const {
  const RpvParameters& p = parameters_[c];
  return {p.rho0, p.k, p.theta, p.rho_c};
}

DirectionalModel::TableGroups Rpv::tableGroups() const {
  // A channel that could go negative (parameters outside the reader's ranges) keeps a group
  // of its own with the clipped ρ as its first component (weights 1, 0).
  TableGroups groups;
  groups.componentsPerGroup = 2;
  std::map<std::vector<double>, std::size_t> groupOfKey;
  for (std::size_t c = 0; c < channels(); ++c) {
    const RpvParameters& p = parameters_[c];
    const bool linear = neverNegative(p);
    const std::vector<double> key = linear ? std::vector<double>{p.k, p.theta} : parameterKey(c);
    const auto [it, inserted] = groupOfKey.emplace(key, groups.representative.size());
    if (inserted) groups.representative.push_back(c);
    groups.groupOfChannel.push_back(it->second);
    groups.weights.push_back(linear ? p.rho0 : 1.0);
    groups.weights.push_back(linear ? p.rho0 * (1 - p.rho_c) : 0.0);
  }
  return groups;
}

void Rpv::evaluateComponents(const BrfGeometry& g, std::size_t representative, double* components) const {
  const RpvParameters& p = parameters_[representative];
  if (!neverNegative(p)) {
    components[0] = brf(g, representative);
    components[1] = 0;
    return;
  }
  const RpvFactors f = rpvFactors(g, p.k, p.theta);
  components[0] = f.minnaert * f.henyeyGreenstein;
  components[1] = components[0] / (1 + f.G);
}

std::shared_ptr<const ReflectanceModel> readRpv(const JsonReader& item, const SpectralGrid& grid, const FileSource&) {
  const std::vector<double> rho0 = readSpectrum(item, "rho0", grid, 0, 1);
  const std::vector<double> k = readSpectrum(item, "k", grid, 0, 2);
  const std::vector<double> theta = readSpectrum(item, "theta", grid, -0.99, 0.99);
  const bool hasRhoC = item.has("rho_c");
  const std::vector<double> rhoC = hasRhoC ? readSpectrum(item, "rho_c", grid, 0, 1) : rho0;
  std::vector<RpvParameters> p(grid.size());
  for (std::size_t c = 0; c < grid.size(); ++c) {
    if (k[c] <= 0) item.fail("k", fmt::format("k > 0 at {}", grid.label(c)));
    p[c] = {rho0[c], k[c], theta[c], rhoC[c]};
  }
  return std::make_shared<Rpv>(std::move(p));
}

}  // namespace plenoscene
