#include "common/csv_table.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "common/atomic_file.hpp"
#include "common/errors.hpp"

namespace ilosa {
namespace {

std::string trim(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  const auto last = text.find_last_not_of(" \t\r");
  return text.substr(first, last - first + 1);
}

std::vector<std::string> split_cells(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream stream(line);
  while (std::getline(stream, cell, ',')) cells.push_back(trim(cell));
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

}  // namespace

CsvTable::CsvTable(std::vector<std::string> header, Eigen::MatrixXd values)
    : header_(std::move(header)), values_(std::move(values)) {
  require(static_cast<Eigen::Index>(header_.size()) == values_.cols(), "CSV table: header has ",
          header_.size(), " columns but the values have ", values_.cols());
}

CsvTable CsvTable::read(const std::string& path) {
  std::ifstream in(path);
  require(static_cast<bool>(in), "cannot read CSV file '", path, "'");
  std::string line;
  const bool has_line = static_cast<bool>(std::getline(in, line));
  // Spreadsheet programs save UTF-8 with a byte-order mark; it is not part of the first name
  // (and a file of only the mark is as empty as one without it).
  const std::string byte_order_mark = "\xEF\xBB\xBF";
  if (line.compare(0, byte_order_mark.size(), byte_order_mark) == 0) {
    line.erase(0, byte_order_mark.size());
  }
  require(has_line && !trim(line).empty(), "CSV file '", path,
          "' is empty: a header row is required");
  CsvTable table;
  table.source_ = path;
  table.header_ = split_cells(line);
  for (std::size_t c = 0; c < table.header_.size(); ++c) {
    require(!table.header_[c].empty(), "CSV file '", path, "': header column ", c + 1,
            " has no name");
    for (std::size_t earlier = 0; earlier < c; ++earlier) {
      require(table.header_[earlier] != table.header_[c], "CSV file '", path, "': header column ",
              c + 1, " repeats the name '", table.header_[c], "' of column ", earlier + 1);
    }
  }
  const std::size_t width = table.header_.size();
  std::vector<double> cells;
  std::size_t line_number = 1;
  while (std::getline(in, line)) {
    ++line_number;
    if (trim(line).empty()) continue;
    const auto row = split_cells(line);
    require(row.size() == width, "CSV file '", path, "' line ", line_number, ": ", row.size(),
            " cells, the header has ", width);
    require(cells.size() + width <= kMaxCsvCells, "CSV file '", path, "' line ", line_number,
            ": more than the limit of ", kMaxCsvCells, " numbers in one table");
    for (std::size_t c = 0; c < width; ++c) {
      char* end = nullptr;
      const double value = std::strtod(row[c].c_str(), &end);
      require(!row[c].empty() && end != nullptr && *end == '\0' && std::isfinite(value),
              "CSV file '", path, "' line ", line_number, " column '", table.header_[c], "': '",
              row[c], "' is not a finite number");
      cells.push_back(value);
    }
  }
  const auto rows = static_cast<Eigen::Index>(cells.size() / width);
  table.values_ =
      Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
          cells.data(), rows, static_cast<Eigen::Index>(width));
  return table;
}

int CsvTable::column_index(const std::string& name) const {
  for (std::size_t c = 0; c < header_.size(); ++c) {
    if (header_[c] == name) return static_cast<int>(c);
  }
  std::string known;
  for (const auto& h : header_) known += (known.empty() ? "" : ", ") + h;
  throw InvalidInput(
      detail::concat("unknown column '", name, "' in '", source_, "'; its columns are: ", known));
}

Eigen::MatrixXd CsvTable::columns(const std::vector<std::string>& names) const {
  Eigen::MatrixXd out(values_.rows(), static_cast<Eigen::Index>(names.size()));
  for (std::size_t i = 0; i < names.size(); ++i) {
    out.col(static_cast<Eigen::Index>(i)) = values_.col(column_index(names[i]));
  }
  return out;
}

void CsvTable::write(const std::string& path, int precision) const {
  std::ostringstream out;
  out.precision(precision);
  for (std::size_t c = 0; c < header_.size(); ++c) out << (c ? "," : "") << header_[c];
  out << '\n';
  for (Eigen::Index r = 0; r < values_.rows(); ++r) {
    for (Eigen::Index c = 0; c < values_.cols(); ++c) out << (c ? "," : "") << values_(r, c);
    out << '\n';
  }
  write_file_atomically(path, out.str());
}

std::vector<std::string> split_list(const std::string& text, const std::string& field) {
  std::vector<std::string> items = split_cells(text);
  require(!items.empty(), field, ": expected a comma-separated list, got '", text, "'");
  for (const auto& item : items) {
    require(!item.empty(), field, ": empty item in list '", text, "'");
  }
  return items;
}

}  // namespace ilosa
