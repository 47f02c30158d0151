// SPDX-License-Identifier: GPL-3.0-or-later
#include "seabem/io/json_matrix.hpp"

namespace seabem::io {

nlohmann::json matrix_json(const Eigen::MatrixXd& m) {
  nlohmann::json j = nlohmann::json::array();
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index c = 0; c < m.cols(); ++c) row.push_back(m(r, c));
    j.push_back(row);
  }
  return j;
}

Eigen::MatrixXd matrix_from_json(const nlohmann::json& j) {
  const auto rows = static_cast<Eigen::Index>(j.size());
  const auto cols = rows ? static_cast<Eigen::Index>(j[0].size()) : 0;
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index r = 0; r < rows; ++r)
    for (Eigen::Index c = 0; c < cols; ++c)
      m(r, c) = j[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)].get<double>();
  return m;
}

nlohmann::json cmatrix_json(const Eigen::MatrixXcd& m) {
  return {{"re", matrix_json(m.real())}, {"im", matrix_json(m.imag())}};
}

Eigen::MatrixXcd cmatrix_from_json(const nlohmann::json& j) {
  const Eigen::MatrixXd re = matrix_from_json(j.at("re")), im = matrix_from_json(j.at("im"));
  Eigen::MatrixXcd m(re.rows(), re.cols());
  m.real() = re;
  m.imag() = im;
  return m;
}

}  // namespace seabem::io
