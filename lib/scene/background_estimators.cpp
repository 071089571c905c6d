#include "scene/background_estimators.h"

namespace plenoscene {

const Registry<BackgroundSettings::Estimator>& backgroundEstimators() {
  using Estimator = BackgroundSettings::Estimator;
  static const Registry<Estimator> estimators = [] {
    Registry<Estimator> r("background estimators", "scene file: /accuracy/background/estimator");
    r.add("gathering", "K cosine-weighted rays per facet (rays), O(N·K), with a standard error", Estimator::Gathering);
    r.add("exact", "every facing pair, one visibility ray per pair, O(N²): the reference", Estimator::Exact);
    r.add("none", "no background irradiance", Estimator::None);
    return r;
  }();
  return estimators;
}

}  // namespace plenoscene
