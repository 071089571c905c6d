// The CSV tables the importers read (docs/atmosphere.md §5): '#' comment lines, one header
// row of column names, then rows of numbers, comma separated. Errors name file and line.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace plenoscene {

struct CsvTable {
  std::string file;
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  std::vector<int> lineOfRow;  // 1-based line numbers, for messages

  // Throws InputError unless the header is exactly `expected`.
  void requireHeader(const std::vector<std::string>& expected) const;
};

CsvTable readCsvTable(const std::string& path);

// Rows of a long-format table grouped by their key columns (all but the last
// `valueColumns`, wavelength last among the keys): for each distinct key tuple, the
// wavelengths and the value columns. Keys are sorted ascending; wavelengths must increase
// within a group.
struct KeyedSpectra {
  std::vector<double> wavelengths_nm;
  std::vector<std::vector<double>> values;  // [valueColumn][wavelength]
};
std::map<std::vector<double>, KeyedSpectra> groupByKeys(const CsvTable& table, std::size_t keyColumns,
                                                       std::size_t valueColumns);

// Resolves a file named in a scene file: relative paths are relative to the scene file's folder.
std::string resolveScenePath(const std::string& sceneFile, const std::string& path);

}  // namespace plenoscene
