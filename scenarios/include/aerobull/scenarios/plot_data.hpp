// The columns of a run's timeseries.csv that its plots draw, copied once into a file of float64
// rows that gnuplot reads without parsing. gnuplot parses a text file again for every curve:
// Case 1's four plots took it 13.8 s from its 13 MB CSV, 3.4 s from this copy (same PNG bytes).
#pragma once

#include <cstddef>
#include <istream>
#include <map>
#include <string>
#include <vector>

namespace aerobull::scenarios {

class PlotData {
 public:
  /// Copies `columns` of `csv_path` (its header names them) into `bin_path`, row by row, each
  /// value parsed as gnuplot parses text (strtod: "nan" is NaN, an undefined point). Throws
  /// std::runtime_error naming the file and line when a column is missing or a row is short.
  PlotData(const std::string& csv_path, const std::string& bin_path,
           const std::vector<std::string>& columns);
  /// Removes the binary file.
  ~PlotData();
  PlotData(const PlotData&) = delete;
  PlotData& operator=(const PlotData&) = delete;

  /// A gnuplot curve of column `y` against column `x`: "'FILE' binary format='%Nfloat64'
  /// using X:Y" with the columns' 1-based positions in the binary rows.
  std::string curve(const std::string& x, const std::string& y) const;
  /// Rows copied.
  long rows() const { return rows_; }

 private:
  void copyRows(std::istream& csv, const std::string& csv_path, std::size_t fields_expected,
                const std::vector<std::size_t>& source_index);

  std::string bin_path_;
  std::map<std::string, int> position_;  // column name -> 1-based position in a binary row
  std::size_t width_ = 0;                // values per binary row
  long rows_ = 0;
};

}  // namespace aerobull::scenarios
