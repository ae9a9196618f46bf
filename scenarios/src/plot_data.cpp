#include "aerobull/scenarios/plot_data.hpp"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace aerobull::scenarios {
namespace {

std::vector<std::string> splitCsvLine(const std::string& line) {
  std::vector<std::string> fields;
  std::istringstream in(line);
  std::string field;
  while (std::getline(in, field, ',')) fields.push_back(field);
  return fields;
}

}  // namespace

PlotData::PlotData(const std::string& csv_path, const std::string& bin_path,
                   const std::vector<std::string>& columns)
    : bin_path_(bin_path) {
  std::ifstream csv(csv_path);
  std::string line;
  if (!csv || !std::getline(csv, line)) throw std::runtime_error("plots: cannot read " + csv_path);
  const std::vector<std::string> header = splitCsvLine(line);
  std::vector<std::size_t> source_index;  // field of the CSV for each binary column
  for (const std::string& name : columns) {
    std::size_t k = 0;
    while (k < header.size() && header[k] != name) ++k;
    if (k == header.size())
      throw std::runtime_error("plots: " + csv_path + " has no column '" + name + "'");
    source_index.push_back(k);
    position_.emplace(name, static_cast<int>(source_index.size()));
  }
  width_ = columns.size();
  try {
    copyRows(csv, csv_path, header.size(), source_index);
  } catch (...) {
    std::remove(bin_path_.c_str());
    throw;
  }
}

void PlotData::copyRows(std::istream& csv, const std::string& csv_path, std::size_t fields_expected,
                        const std::vector<std::size_t>& source_index) {
  std::ofstream bin(bin_path_, std::ios::binary | std::ios::trunc);
  if (!bin) throw std::runtime_error("plots: cannot write " + bin_path_);
  std::string line;
  std::vector<double> row(source_index.size());
  for (long line_no = 2; std::getline(csv, line); ++line_no) {
    const std::vector<std::string> fields = splitCsvLine(line);
    for (std::size_t c = 0; c < source_index.size(); ++c) {
      if (source_index[c] >= fields.size()) {
        throw std::runtime_error("plots: " + csv_path + ":" + std::to_string(line_no) + ": " +
                                 std::to_string(fields.size()) + " fields (expected " +
                                 std::to_string(fields_expected) + ")");
      }
      row[c] = std::strtod(fields[source_index[c]].c_str(), nullptr);
    }
    bin.write(reinterpret_cast<const char*>(row.data()),
              static_cast<std::streamsize>(row.size() * sizeof(double)));
    ++rows_;
  }
  if (!bin.flush()) throw std::runtime_error("plots: cannot write " + bin_path_);
}

PlotData::~PlotData() { std::remove(bin_path_.c_str()); }

std::string PlotData::curve(const std::string& x, const std::string& y) const {
  return "'" + bin_path_ + "' binary format='%" + std::to_string(width_) + "float64' using " +
         std::to_string(position_.at(x)) + ":" + std::to_string(position_.at(y));
}

}  // namespace aerobull::scenarios
