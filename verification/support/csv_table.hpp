#pragma once
// Reads a numeric CSV file written by io::CsvWriter (one header line, then rows of
// numbers), for tests that check a case's output files. Header-only.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace fsi::testing {

/// The rows of `file`; `header` receives the column names.
inline std::vector<std::vector<double>> read_csv(const std::filesystem::path& file,
                                                 std::vector<std::string>& header) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  std::stringstream hs(line);
  for (std::string h; std::getline(hs, h, ',');) header.push_back(h);
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::stringstream ls(line);
    std::vector<double> r;
    for (std::string v; std::getline(ls, v, ',');) r.push_back(std::stod(v));
    rows.push_back(r);
  }
  return rows;
}

/// Index of the column `name` in a header of read_csv; a failed expectation (and the
/// header's size, out of range for any row) if there is none.
inline std::size_t csv_column(const std::vector<std::string>& header, const std::string& name) {
  const auto it = std::find(header.begin(), header.end(), name);
  EXPECT_NE(it, header.end()) << "no column '" << name << "'";
  return static_cast<std::size_t>(it - header.begin());
}

}  // namespace fsi::testing
