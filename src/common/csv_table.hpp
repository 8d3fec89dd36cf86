#pragma once
// A numeric CSV table with a header row: the format of demonstrations, event streams, LASA
// shapes and every time series this project writes.
#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace ilosa {

/// The most numbers one table may hold (400 MB of doubles): an hour of the 1 kHz time series
/// has 3.6e6 rows of a few dozen columns; a larger file is refused before it exhausts memory.
inline constexpr std::size_t kMaxCsvCells = 50'000'000;

class CsvTable {
 public:
  /// Reads `path`. Throws InvalidInput naming the file, line and column on a missing file, an
  /// empty file, a repeated column name, a row of the wrong width, a cell that is not a finite
  /// number, or more than kMaxCsvCells numbers. A UTF-8 byte-order mark before the header is
  /// skipped.
  static CsvTable read(const std::string& path);

  CsvTable() = default;
  CsvTable(std::vector<std::string> header, Eigen::MatrixXd values);

  const std::vector<std::string>& header() const { return header_; }
  const Eigen::MatrixXd& values() const { return values_; }
  Eigen::Index rows() const { return values_.rows(); }

  /// Index of the named column; throws InvalidInput listing the known columns if absent.
  int column_index(const std::string& name) const;
  /// The named columns, in the order given, as an rows() × names.size() matrix.
  Eigen::MatrixXd columns(const std::vector<std::string>& names) const;

  /// Writes the table atomically (temporary file, then rename), `precision` significant digits.
  void write(const std::string& path, int precision = 12) const;

 private:
  std::string source_ = "<memory>";
  std::vector<std::string> header_;
  Eigen::MatrixXd values_;
};

/// Splits "a,b,c" into {"a","b","c"}, trimming spaces; an empty item is an error naming `field`.
std::vector<std::string> split_list(const std::string& text, const std::string& field);

}  // namespace ilosa
