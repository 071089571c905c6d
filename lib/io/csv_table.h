// The one reader of comma-separated input: the table atmosphere's parts (docs/atmosphere.md
// §5), the path table, tabulated BRFs (docs/reflectance.md §4), the query's points
// (docs/query.md) and comma-separated number lists such as a store's wavelengths.
//
// The format:
// - lines end in LF or CRLF; a UTF-8 byte-order mark at the start is skipped;
// - blank lines and lines whose first non-blank character is '#' are skipped;
// - the first other line is the header: column names, each non-empty and unique;
// - every further line is one row with exactly as many fields as the header has names;
// - fields are separated by ',' and trimmed of spaces and tabs; a field may be quoted
//   (RFC 4180: "a, b", "" standing for one quote inside it), and may then hold commas, '#'
//   and line ends (a row's line is the one it starts on);
// - in a numeric table (readCsvTable) every field is a finite number in C syntax (strtod):
//   nan, inf and values beyond the range of double are rejected.
// Every error is an InputError naming the file and the line ("file:line: column k (name):
// expected ..., got ...").
#pragma once

#include <map>
#include <string>
#include <vector>

namespace plenoscene {

// A table of text fields, as read (quotes removed).
struct CsvText {
  std::string file;
  int headerLine = 0;  // 1-based line of the header row
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<int> lineOfRow;  // 1-based line of each row
};

// `text` holds the file's contents; `file` names it in messages. `kind` names what the file
// holds in the message of a file that cannot be opened ("the tabulated BRF file").
CsvText parseCsvText(const std::string& text, const std::string& file);
CsvText readCsvText(const std::string& path, const std::string& kind = "CSV");

// A table of numbers: at least one data row.
struct CsvTable {
  std::string file;
  int headerLine = 0;
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  std::vector<int> lineOfRow;  // 1-based line numbers, for messages

  // Throws InputError, naming the header's line, unless the header is exactly `expected`.
  void requireHeader(const std::vector<std::string>& expected) const;
  // "file:line" of a data row, the prefix of a message about it.
  std::string where(std::size_t row) const;
};

CsvTable parseCsvTable(const std::string& text, const std::string& file);
CsvTable readCsvTable(const std::string& path, const std::string& kind = "CSV");

// One field as a finite number in C syntax (strtod); `what` names it in the message
// ("file:line: column k (name)").
double parseCsvNumber(const std::string& field, const std::string& what);

// The numbers of one comma-separated line ("450,550,650"); `where` names the line in messages
// ("store.vdb: metadata 'wavelengths_nm'"). An empty line gives no number.
std::vector<double> parseCsvNumbers(const std::string& line, const std::string& where);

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
