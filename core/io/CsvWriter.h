#pragma once
// Writes a numeric time series as CSV (timeseries.csv beside run.h5): one header line, one
// row per call, numbers in full double precision ("%.17g" round-trips) so the CSV and the
// HDF5 file hold the same values. The row buffer is reused: appending allocates nothing
// once the first row has been formatted. Rows are flushed to the OS every `flushEvery` rows
// and on destruction, so an interrupted run leaves a complete CSV up to its last block.
#include <cstdio>
#include <span>
#include <string>
#include <vector>

namespace rotorsim {

class CsvWriter {
 public:
  // Creates (truncates) `path`; an unwritable path is an InputError naming it.
  CsvWriter(const std::string& path, const std::vector<std::string>& header, int flushEvery = 64);
  ~CsvWriter();
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  // One row; values.size() must equal the header's column count (std::invalid_argument).
  void writeRow(std::span<const double> values);
  void flush();
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::FILE* file_ = nullptr;
  std::size_t columns_ = 0;
  int flushEvery_ = 64, sinceFlush_ = 0;
  std::string line_;  // reused row buffer
};

}  // namespace rotorsim
