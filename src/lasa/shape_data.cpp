#include "lasa/shape_data.hpp"

#include <cmath>
#include <filesystem>

#include "common/csv_table.hpp"
#include "common/errors.hpp"

namespace ilosa::lasa {

Shape load_shape(const std::string& path, double unit_m) {
  require(unit_m > 0 && std::isfinite(unit_m), "lasa: unit_m must be > 0, got ", unit_m);
  const CsvTable table = CsvTable::read(path);
  const Eigen::MatrixXd v = table.columns({"demo", "t", "x", "y", "vx", "vy"});
  require(v.rows() > 0, path, ": no samples");
  Shape shape;
  shape.name = std::filesystem::path(path).stem().string();
  shape.unit_m = unit_m;
  Eigen::Index begin = 0;
  while (begin < v.rows()) {
    const double index = v(begin, 0);
    const auto expected = static_cast<double>(shape.demos.size());
    // Row r of the table is line r + 2 of the file (the header is line 1).
    require(index == expected, path, " line ", begin + 2, ": column 'demo' is ", index,
            ", expected ", expected, " (demonstrations numbered 0, 1, 2, … in contiguous blocks)");
    Eigen::Index end = begin;
    while (end < v.rows() && v(end, 0) == index) ++end;
    const Eigen::Index n = end - begin;
    require(n >= 2, path, ": demonstration ", index, " has ", n, " sample(s), needs at least 2");
    for (Eigen::Index r = begin + 1; r < end; ++r)
      require(v(r, 1) > v(r - 1, 1), path, " line ", r + 2, ": column 't' is ", v(r, 1),
              ", not after the previous sample's ", v(r - 1, 1));
    Demonstration demo;
    demo.t = v.block(begin, 1, n, 1);
    demo.position = v.block(begin, 2, n, 2) * unit_m;
    demo.velocity = v.block(begin, 4, n, 2) * unit_m;
    shape.demos.push_back(std::move(demo));
    begin = end;
  }
  return shape;
}

TrainingSet subsample(const Shape& shape, int first, int every) {
  require(first >= 0, "lasa: first_sample must be >= 0, got ", first);
  require(every >= 1, "lasa: every must be >= 1, got ", every);
  Eigen::Index rows = 0;
  for (const auto& d : shape.demos)
    if (d.t.size() > first) rows += (d.t.size() - first + every - 1) / every;
  require(rows > 0, "lasa: first_sample ", first, " is past the end of every demonstration of '",
          shape.name, "'");
  TrainingSet set{Eigen::MatrixXd(rows, 2), Eigen::MatrixXd(rows, 2)};
  Eigen::Index row = 0;
  for (const auto& d : shape.demos) {
    for (Eigen::Index i = first; i < d.t.size(); i += every, ++row) {
      set.X.row(row) = d.position.row(i);
      set.Y.row(row) = d.velocity.row(i);
    }
  }
  return set;
}

}  // namespace ilosa::lasa
