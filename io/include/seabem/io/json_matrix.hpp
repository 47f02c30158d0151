// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Matrices in seabem's JSON files: a real matrix is an array of rows, a complex one the object
/// {"re": rows, "im": rows}.
#include <Eigen/Core>
#include <nlohmann/json.hpp>

namespace seabem::io {

nlohmann::json matrix_json(const Eigen::MatrixXd& m);
/// Throws nlohmann::json::exception on a malformed array.
Eigen::MatrixXd matrix_from_json(const nlohmann::json& j);
nlohmann::json cmatrix_json(const Eigen::MatrixXcd& m);
Eigen::MatrixXcd cmatrix_from_json(const nlohmann::json& j);

}  // namespace seabem::io
