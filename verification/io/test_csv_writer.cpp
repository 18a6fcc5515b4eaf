// CsvWriter: the header line, one row per record, values that read back exactly
// (the header promises full precision: the shortest representation that
// round-trips, so a verification script reading the CSV sees the double the
// solver had), a row of the wrong length refused, and an unwritable file an
// fsi::Error naming it.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "io/csv_writer.hpp"

namespace fs = std::filesystem;

namespace {

fs::path temp_file(const std::string& name) {
  return fs::temp_directory_path() / ("fsi_test_csv_" + std::to_string(::getpid()) + "_" + name);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) cells.push_back(cell);
  return cells;
}

}  // namespace

TEST(CsvWriter, HeaderAndRowsReadBackExactly) {
  const fs::path f = temp_file("rows.csv");
  const std::vector<std::vector<double>> rows = {
      {0.1, 1.0 / 3.0, std::numbers::pi},
      {-2.5e17, 4.9406564584124654e-324, 1.0 + std::numeric_limits<double>::epsilon()},
      {0.0, -0.0, 123456789.01234567}};
  {
    fsi::io::CsvWriter w(f, {"time", "load_factor", "A_uz"});
    for (const auto& r : rows) w.row(r);
  }
  std::ifstream in(f);
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  EXPECT_EQ(line, "time,load_factor,A_uz");
  for (const auto& r : rows) {
    ASSERT_TRUE(std::getline(in, line));
    const auto cells = split(line);
    ASSERT_EQ(cells.size(), r.size()) << line;
    for (std::size_t i = 0; i < r.size(); ++i)
      EXPECT_EQ(std::strtod(cells[i].c_str(), nullptr), r[i])
          << "cell '" << cells[i] << "' does not read back as " << r[i];
  }
  EXPECT_FALSE(std::getline(in, line));
  fs::remove(f);
}

TEST(CsvWriter, RowOfTheWrongLengthIsRefused) {
  const fs::path f = temp_file("short.csv");
  fsi::io::CsvWriter w(f, {"a", "b"});
  EXPECT_THROW(w.row({1.0}), std::logic_error);
  EXPECT_THROW(w.row({1.0, 2.0, 3.0}), std::logic_error);
  fs::remove(f);
}

TEST(CsvWriter, UnwritableFileIsAnErrorNamingIt) {
  const fs::path f = temp_file("no_such_folder") / "x.csv";
  try {
    fsi::io::CsvWriter w(f, {"a"});
    ADD_FAILURE() << "no error";
  } catch (const fsi::Error& e) {
    EXPECT_NE(std::string(e.what()).find("x.csv"), std::string::npos) << e.what();
  }
}
