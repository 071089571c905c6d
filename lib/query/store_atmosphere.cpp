#include "query/store_atmosphere.h"

#include "core/error.h"

#include <fmt/format.h>

namespace plenoscene {

RebuiltAtmosphere atmosphereOfStore(const LightFieldStore& store, const std::string& path) {
  const nlohmann::json& model = store.description().atmosphereModel;
  if (model.is_null()) {
    throw InputError(
        fmt::format("{}: a store of format {} carries no atmosphere model (format 2 and later do): "
                    "run `plenoscene simulate` again to query it",
                    path, store.formatVersion()));
  }
  return rebuildAtmosphere(model, store.description().grid, path);
}

}  // namespace plenoscene
