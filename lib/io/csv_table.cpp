#include "io/csv_table.h"

#include "core/error.h"

#include <fmt/format.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace plenoscene {
namespace {

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream ss(line);
  std::string f;
  while (std::getline(ss, f, ',')) fields.push_back(trim(f));
  if (!line.empty() && line.back() == ',') fields.push_back("");
  return fields;
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ",") + x;
  return s;
}

}  // namespace

void CsvTable::requireHeader(const std::vector<std::string>& expected) const {
  if (header != expected) {
    throw InputError(fmt::format("{}: expected the header row \"{}\", got \"{}\"", file, joined(expected), joined(header)));
  }
}

CsvTable readCsvTable(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(fmt::format("{}: cannot open the file", path));
  CsvTable t;
  t.file = path;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    const std::string text = trim(line);
    if (text.empty() || text[0] == '#') continue;
    const std::vector<std::string> fields = split(text);
    if (t.header.empty()) {
      t.header = fields;
      continue;
    }
    if (fields.size() != t.header.size()) {
      throw InputError(fmt::format("{}:{}: expected {} comma-separated values, got {}", path, number, t.header.size(),
                                   fields.size()));
    }
    std::vector<double> row;
    for (std::size_t column = 0; column < fields.size(); ++column) {
      const std::string& f = fields[column];
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(f.c_str(), &end);
      if (f.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v)) {
        throw InputError(fmt::format("{}:{}: column {} ({}): expected a number, got \"{}\"", path, number, column + 1,
                                     t.header[column], f));
      }
      row.push_back(v);
    }
    t.rows.push_back(std::move(row));
    t.lineOfRow.push_back(number);
  }
  if (t.header.empty()) throw InputError(fmt::format("{}: no header row", path));
  if (t.rows.empty()) throw InputError(fmt::format("{}: no data rows", path));
  return t;
}

std::map<std::vector<double>, KeyedSpectra> groupByKeys(const CsvTable& t, std::size_t keyColumns,
                                                       std::size_t valueColumns) {
  std::map<std::vector<double>, KeyedSpectra> groups;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const std::vector<double>& row = t.rows[r];
    const std::vector<double> key(row.begin(), row.begin() + static_cast<long>(keyColumns) - 1);
    KeyedSpectra& g = groups[key];
    const double w = row[keyColumns - 1];
    if (!g.wavelengths_nm.empty() && w <= g.wavelengths_nm.back()) {
      throw InputError(fmt::format("{}:{}: wavelengths must increase within each group of {}: {} nm follows {} nm",
                                   t.file, t.lineOfRow[r], joined({t.header.begin(), t.header.begin() + static_cast<long>(keyColumns) - 1}),
                                   w, g.wavelengths_nm.back()));
    }
    g.wavelengths_nm.push_back(w);
    g.values.resize(valueColumns);
    for (std::size_t v = 0; v < valueColumns; ++v) g.values[v].push_back(row[keyColumns + v]);
  }
  return groups;
}

std::string resolveScenePath(const std::string& sceneFile, const std::string& path) {
  const std::filesystem::path p(path);
  if (p.is_absolute()) return path;
  return (std::filesystem::path(sceneFile).parent_path() / p).string();
}

}  // namespace plenoscene
