#include "lightfield/lobe_bases.h"

#include "lightfield/healpix_basis.h"
#include "lightfield/spherical_harmonics_basis.h"

namespace plenoscene {
namespace {

template <class Basis>
std::unique_ptr<LobeBasis> make(int order) {
  return std::make_unique<Basis>(order);
}

}  // namespace

const Registry<LobeBasisFactory>& lobeBases() {
  static const Registry<LobeBasisFactory> bases = [] {
    Registry<LobeBasisFactory> r("lobe bases", "scene file: /output/store/basis");
    r.add("sh", "real spherical harmonics of degree order", make<SphericalHarmonicsBasis>);
    r.add("healpix", "radiance at the 12·order² HEALPix directions (order: N_side)", make<HealpixBasis>);
    return r;
  }();
  return bases;
}

std::unique_ptr<LobeBasis> makeLobeBasis(const std::string& name, int order) {
  return lobeBases().get(name, "lobe basis")(order);
}

}  // namespace plenoscene
