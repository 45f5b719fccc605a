#pragma once
// A numeric table read from a CSV file: one header line of column names, then rows of
// numbers. Lines starting with '#' are comments (they carry the provenance of a table, e.g.
// assets/temperatures_default.csv explains its estimate there); blank lines are skipped.
// Every error is an InputError naming "file:line" and what was expected, because these
// tables come from users.
#include <string>
#include <vector>

namespace rotorsim {

struct CsvTable {
  std::string source;                    // file name (or a label) used in error messages
  std::vector<std::string> header;       // column names, trimmed
  int headerLine = 0;                    // 1-based line of the header
  std::vector<std::vector<double>> rows; // rows[r][c], every row has header.size() values
  std::vector<int> rowLine;              // 1-based line of each row, for error messages
};

// Parse CSV text; `source` names it in errors. Throws InputError on: no header, no data
// rows, a row with a different number of fields than the header, a field that is not a
// finite number, duplicate or empty column names.
CsvTable parseCsv(const std::string& text, const std::string& source);

// Read and parse a file; an unreadable file is an InputError naming it.
CsvTable readCsvFile(const std::string& path);

// Index of a column by name; throws InputError "file:headerLine: missing column 'name'
// (columns: ...)" when absent.
int csvColumn(const CsvTable& table, const std::string& name);

}  // namespace rotorsim
