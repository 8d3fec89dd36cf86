#pragma once
// Reads tests/gp/fixtures/sklearn_gp.json (written by make_sklearn_fixtures.py).
#include <fstream>
#include <string>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

namespace ilosa::testing {

inline nlohmann::json load_sklearn_fixtures() {
  std::ifstream in(std::string(ILOSA_SOURCE_DIR) + "/tests/gp/fixtures/sklearn_gp.json");
  return nlohmann::json::parse(in);
}

inline Eigen::MatrixXd to_matrix(const nlohmann::json& rows) {
  Eigen::MatrixXd m(static_cast<Eigen::Index>(rows.size()),
                    static_cast<Eigen::Index>(rows.at(0).size()));
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) m(i, j) = rows.at(i).at(j).get<double>();
  return m;
}

inline Eigen::VectorXd to_vector(const nlohmann::json& values) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(values.size()));
  for (Eigen::Index i = 0; i < v.size(); ++i) v(i) = values.at(i).get<double>();
  return v;
}

}  // namespace ilosa::testing
