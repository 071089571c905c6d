#include "study/study_table.h"

#include "core/error.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace plenoscene {
namespace {

// RFC 4180: a field holding a comma, quote or line break is quoted, quotes doubled.
std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string quoted = "\"";
  for (char c : s) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

std::string markdownField(const std::string& s) {
  std::string escaped;
  for (char c : s) escaped += c == '|' ? std::string("\\|") : std::string(1, c);
  return escaped;
}

}  // namespace

StudyTable::Cell StudyTable::number(double value, const std::string& markdownFormat) {
  if (!std::isfinite(value)) throw NumericalError(fmt::format("study table: a value is not finite ({})", value));
  return {fmt::format(fmt::runtime(markdownFormat), value), value, true};
}

StudyTable::Cell StudyTable::text(std::string value) { return {std::move(value), 0, false}; }

StudyTable::StudyTable(std::vector<std::string> headers) : headers_(std::move(headers)) {}

void StudyTable::addRow(std::vector<Cell> row) {
  if (row.size() != headers_.size()) {
    throw std::logic_error(fmt::format("study table: a row of {} cells for {} columns", row.size(), headers_.size()));
  }
  rows_.push_back(std::move(row));
}

std::string StudyTable::csv() const {
  std::string out;
  for (std::size_t c = 0; c < headers_.size(); ++c) out += (c ? "," : "") + csvField(headers_[c]);
  out += "\n";
  for (const auto& row : rows_) {
    for (std::size_t c = 0; c < row.size(); ++c) {
      out += c ? "," : "";
      out += row[c].isNumber ? fmt::format("{:.9g}", row[c].number) : csvField(row[c].text);
    }
    out += "\n";
  }
  return out;
}

std::string StudyTable::markdown() const {
  std::string out = "|";
  for (const std::string& h : headers_) out += " " + markdownField(h) + " |";
  out += "\n|";
  for (std::size_t c = 0; c < headers_.size(); ++c) out += "---|";
  out += "\n";
  for (const auto& row : rows_) {
    out += "|";
    for (const Cell& cell : row) out += " " + markdownField(cell.text) + " |";
    out += "\n";
  }
  return out;
}

}  // namespace plenoscene
