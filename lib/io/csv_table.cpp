#include "io/csv_table.h"

#include "core/error.h"
#include "io/file_source.h"

#include <fmt/format.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>

namespace plenoscene {
namespace {

bool blank(char c) { return c == ' ' || c == '\t'; }

std::string trim(const std::string& s) {
  std::size_t a = 0, b = s.size();
  while (a < b && blank(s[a])) ++a;
  while (b > a && blank(s[b - 1])) --b;
  return s.substr(a, b - a);
}

std::string joined(const std::vector<std::string>& v, const char* separator = ",") {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? separator : "") + v[i];
  return s;
}

// Names a field in messages: "column 3 (z_m)", or "column 3" before the header is known.
using FieldName = std::function<std::string(std::size_t index)>;

FieldName columnsOf(const std::vector<std::string>* header) {
  return [header](std::size_t k) {
    if (header && k < header->size()) return fmt::format("column {} ({})", k + 1, (*header)[k]);
    return fmt::format("column {}", k + 1);
  };
}

// The fields of the record starting at text[pos] (the start of a line, not blank, not a
// comment), trimmed, quotes removed; `pos` moves past the record's line end. A quoted field
// may hold line ends: `line` counts them. `where` is "file:line" of the record's first line.
std::vector<std::string> readRecord(const std::string& text, std::size_t& pos, int& line, const std::string& where,
                                    const FieldName& name) {
  std::vector<std::string> fields;
  const std::size_t n = text.size();
  const auto lineEnd = [&](std::size_t i) {
    return i >= n || text[i] == '\n' || (text[i] == '\r' && (i + 1 >= n || text[i + 1] == '\n'));
  };
  std::size_t i = pos;
  while (true) {
    while (i < n && blank(text[i])) ++i;
    const std::size_t k = fields.size();
    if (i < n && text[i] == '"') {
      std::string value;
      bool closed = false;
      for (++i; i < n; ++i) {
        if (text[i] == '"') {
          if (i + 1 < n && text[i + 1] == '"') {
            value += '"';
            ++i;
            continue;
          }
          closed = true;
          ++i;
          break;
        }
        if (text[i] == '\r' && i + 1 < n && text[i + 1] == '\n') continue;  // CRLF inside quotes reads as LF
        if (text[i] == '\n') ++line;
        value += text[i];
      }
      if (!closed) {
        throw InputError(
            fmt::format("{}: {}: expected a closing quote '\"' for the field opened on this line, got "
                        "the end of the file",
                        where, name(k)));
      }
      while (i < n && blank(text[i])) ++i;
      if (!lineEnd(i) && text[i] != ',') {
        std::size_t e = i;
        while (!lineEnd(e)) ++e;
        throw InputError(fmt::format("{}: {}: expected ',' or the line end after the closing quote, got \"{}\"", where,
                                     name(k), text.substr(i, e - i)));
      }
      fields.push_back(std::move(value));
    } else {
      std::size_t end = i;
      while (!lineEnd(end) && text[end] != ',') ++end;
      std::string value = trim(text.substr(i, end - i));
      if (value.find('"') != std::string::npos) {
        throw InputError(
            fmt::format("{}: {}: expected a quote '\"' only around a whole field, got \"{}\"", where, name(k), value));
      }
      fields.push_back(std::move(value));
      i = end;
    }
    if (lineEnd(i)) break;
    ++i;  // the comma; a trailing one ends the record with an empty field
  }
  if (i < n && text[i] == '\r') ++i;
  if (i < n) ++i;  // the LF
  pos = i;
  return fields;
}

}  // namespace

double parseCsvNumber(const std::string& field, const std::string& what) {
  if (field.empty()) throw InputError(fmt::format("{}: expected a number, got an empty field", what));
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(field.c_str(), &end);
  if (end == field.c_str() || *end != '\0') {
    throw InputError(fmt::format("{}: expected a number, got \"{}\"", what, field));
  }
  if (!std::isfinite(v)) {
    throw InputError(
        fmt::format("{}: expected a finite number (no nan or inf, within ±1.8e308), got \"{}\"", what, field));
  }
  return v;
}

CsvText parseCsvText(const std::string& text, const std::string& file) {
  CsvText t;
  t.file = file;
  std::size_t pos = text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;
  int number = 0;  // the line that starts at `pos`, less one
  while (pos < text.size()) {
    ++number;
    const std::size_t first = text.find_first_not_of(" \t", pos);
    if (first == std::string::npos || text[first] == '\n' || text[first] == '\r' || text[first] == '#') {
      const std::size_t end = text.find('\n', pos);  // a blank or comment line
      pos = end == std::string::npos ? text.size() : end + 1;
      continue;
    }
    const int line = number;
    const std::string where = fmt::format("{}:{}", file, line);
    if (t.header.empty()) {
      t.header = readRecord(text, pos, number, where, columnsOf(nullptr));
      t.headerLine = line;
      for (std::size_t k = 0; k < t.header.size(); ++k) {
        if (t.header[k].empty()) {
          throw InputError(
              fmt::format("{}: header row: column {}: expected a column name, got an empty field", where, k + 1));
        }
        for (std::size_t j = 0; j < k; ++j) {
          if (t.header[j] == t.header[k]) {
            throw InputError(
                fmt::format("{}: header row: column {}: expected a unique column name, got \"{}\" "
                            "again (column {})",
                            where, k + 1, t.header[k], j + 1));
          }
        }
      }
      continue;
    }
    std::vector<std::string> fields = readRecord(text, pos, number, where, columnsOf(&t.header));
    const std::size_t expected = t.header.size();
    if (fields.size() < expected) {
      const std::vector<std::string> missing(t.header.begin() + static_cast<long>(fields.size()), t.header.end());
      throw InputError(fmt::format("{}: expected {} comma-separated values ({}), got {}: no value for {}", where,
                                   expected, joined(t.header), fields.size(), joined(missing, ", ")));
    }
    if (fields.size() > expected) {
      throw InputError(
          fmt::format("{}: expected {} comma-separated values ({}), got {}: \"{}\" after the last "
                      "column ({})",
                      where, expected, joined(t.header), fields.size(), fields[expected], t.header.back()));
    }
    t.rows.push_back(std::move(fields));
    t.lineOfRow.push_back(line);
  }
  if (t.header.empty()) throw InputError(fmt::format("{}: expected a header row of column names, got none", file));
  return t;
}

CsvText readCsvText(const std::string& path, const std::string& kind) {
  return parseCsvText(readTextFile(path, kind), path);
}

void CsvTable::requireHeader(const std::vector<std::string>& expected) const {
  if (header != expected) {
    throw InputError(fmt::format("{}:{}: expected the header row \"{}\", got \"{}\"", file, headerLine,
                                 joined(expected), joined(header)));
  }
}

std::string CsvTable::where(std::size_t row) const { return fmt::format("{}:{}", file, lineOfRow.at(row)); }

CsvTable parseCsvTable(const std::string& text, const std::string& file) {
  CsvText csv = parseCsvText(text, file);
  if (csv.rows.empty()) {
    throw InputError(
        fmt::format("{}: expected data rows after the header row (line {}), got none", file, csv.headerLine));
  }
  CsvTable t;
  t.file = file;
  t.headerLine = csv.headerLine;
  t.header = std::move(csv.header);
  t.lineOfRow = std::move(csv.lineOfRow);
  t.rows.reserve(csv.rows.size());
  for (std::size_t r = 0; r < csv.rows.size(); ++r) {
    std::vector<double> row;
    row.reserve(t.header.size());
    for (std::size_t k = 0; k < t.header.size(); ++k) {
      row.push_back(
          parseCsvNumber(csv.rows[r][k], fmt::format("{}:{}: column {} ({})", file, t.lineOfRow[r], k + 1, t.header[k])));
    }
    t.rows.push_back(std::move(row));
  }
  return t;
}

CsvTable readCsvTable(const std::string& path, const std::string& kind) {
  return parseCsvTable(readTextFile(path, kind), path);
}

std::vector<double> parseCsvNumbers(const std::string& line, const std::string& where) {
  if (trim(line).empty()) return {};
  const FieldName value = [](std::size_t k) { return fmt::format("value {}", k + 1); };
  std::vector<double> numbers;
  std::size_t pos = 0;
  int lines = 1;
  const std::vector<std::string> fields = readRecord(line, pos, lines, where, value);
  if (pos < line.size()) throw InputError(fmt::format("{}: expected one line of numbers, got several lines", where));
  for (std::size_t k = 0; k < fields.size(); ++k) numbers.push_back(parseCsvNumber(fields[k], where + ": " + value(k)));
  return numbers;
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
      const std::vector<std::string> keys(t.header.begin(), t.header.begin() + static_cast<long>(keyColumns) - 1);
      throw InputError(fmt::format("{}: wavelengths must increase within each group of {}: {} nm follows {} nm",
                                   t.where(r), joined(keys), w, g.wavelengths_nm.back()));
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
