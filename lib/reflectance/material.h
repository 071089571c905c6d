// A named material of the scene: its reflectance model.
#pragma once

#include "reflectance/reflectance_model.h"

#include <memory>
#include <string>

namespace plenoscene {

struct Material {
  std::string name;
  std::shared_ptr<const ReflectanceModel> reflectance;
};

}  // namespace plenoscene
