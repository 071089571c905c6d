// A table of an accuracy study, written both as CSV (numbers to 9 significant digits, for
// tools) and as a markdown table (numbers in each column's own format, for people).
#pragma once

#include <string>
#include <vector>

namespace plenoscene {

class StudyTable {
 public:
  struct Cell {
    std::string text;  // as shown in markdown
    double number = 0;
    bool isNumber = false;
  };
  // A number shown with an fmt format such as "{:.4g}" or "{:+.2e}". Throws
  // NumericalError for a value that is not finite, naming the column's context.
  static Cell number(double value, const std::string& markdownFormat = "{:.4g}");
  static Cell text(std::string value);

  explicit StudyTable(std::vector<std::string> headers);
  void addRow(std::vector<Cell> row);  // as many cells as headers

  std::size_t rows() const { return rows_.size(); }
  const std::vector<std::string>& headers() const { return headers_; }
  std::string csv() const;
  std::string markdown() const;

 private:
  std::vector<std::string> headers_;
  std::vector<std::vector<Cell>> rows_;
};

}  // namespace plenoscene
