#include "io/csv_writer.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "core/error.hpp"

namespace fsi::io {

CsvWriter::CsvWriter(const std::filesystem::path& file, std::vector<std::string> columns)
    : file_(file), out_(file), columns_(columns.size()) {
  if (!out_) throw Error(fmt::format("{}: cannot open for writing", file.string()));
  for (std::size_t i = 0; i < columns.size(); ++i) out_ << (i ? "," : "") << columns[i];
  out_ << '\n';
}

void CsvWriter::row(const std::vector<double>& values) {
  if (values.size() != columns_)
    throw std::logic_error(fmt::format("CSV row of {} values for {} columns", values.size(), columns_));
  // "{}": the shortest text that reads back as the same double (full precision, as promised).
  for (std::size_t i = 0; i < values.size(); ++i) out_ << (i ? "," : "") << fmt::format("{}", values[i]);
  out_ << '\n';
  out_.flush();
}

}  // namespace fsi::io
