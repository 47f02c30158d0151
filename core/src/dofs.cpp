// SPDX-License-Identifier: GPL-3.0-or-later
#include "seabem/core/dofs.hpp"

#include "seabem/error.hpp"

namespace seabem {

std::string dof_name(int dof, const std::vector<std::string>& body_names) {
  SEABEM_REQUIRE(dof >= 0 && dof < 6 * static_cast<int>(body_names.size()), "dof_name: DOF index out of range");
  const std::string motion = kDofNames[static_cast<std::size_t>(dof % 6)];
  if (body_names.size() == 1) return motion;
  return body_names[static_cast<std::size_t>(dof / 6)] + kDofSeparator + motion;
}

std::vector<std::string> dof_names(const std::vector<std::string>& body_names) {
  std::vector<std::string> out;
  for (int k = 0; k < 6 * static_cast<int>(body_names.size()); ++k) out.push_back(dof_name(k, body_names));
  return out;
}

}  // namespace seabem
