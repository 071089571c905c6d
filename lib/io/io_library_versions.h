// Versions of the libraries the io layer writes files with (run time where the library
// reports it): for `plenoscene --version` and report.json.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace plenoscene {

std::vector<std::pair<std::string, std::string>> ioLibraryVersions();

}  // namespace plenoscene
