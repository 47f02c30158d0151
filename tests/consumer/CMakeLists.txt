# SPDX-License-Identifier: GPL-3.0-or-later
# A project outside seabem that uses an installed seabem (tests/consumer/run.sh builds it against a
# temporary prefix): find_package(seabem) and its imported targets.
cmake_minimum_required(VERSION 3.20)
project(seabem_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(seabem 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE seabem::solver seabem::io)
