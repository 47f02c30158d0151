# SPDX-License-Identifier: GPL-3.0-or-later
# seabem::strip — 2-D sections for the strip-theory mode (docs/strip.md): the deep-water 2-D
# free-surface Green function and the close-fit source method for single and twin sections.
add_library(seabem_strip STATIC
  src/green2d.cpp
  src/section.cpp
  src/hull.cpp
  src/nonlinear.cpp
)
target_include_directories(seabem_strip PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(seabem_strip PUBLIC seabem::core seabem::mesh seabem::solver Eigen3::Eigen PRIVATE OpenMP::OpenMP_CXX)
add_library(seabem::strip ALIAS seabem_strip)
