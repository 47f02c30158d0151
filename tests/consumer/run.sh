#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The install test (ctest install_consumer): `cmake --install` of the build tree into a temporary
# prefix, then from that prefix alone: a CMake project (find_package(seabem)), a program built with
# pkg-config, the Python module and the CLI.
#   run.sh BUILD_DIR SOURCE_DIR PYTHON PYTHON_DIR LIBDIR
set -euo pipefail
build=$1 source=$2 python=$3 pydir=$4 libdir=$5
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix
cmake --install "$build" --prefix "$prefix" >"$work/install.log"
echo "installed $(wc -l <"$work/install.log") files into a temporary prefix"
test -x "$prefix/bin/seabem"
test -f "$prefix/$libdir/cmake/seabem/seabemConfig.cmake"
test -f "$prefix/include/seabem/solver/solver.hpp"

cmake -S "$source/tests/consumer" -B "$work/cmake" -G Ninja -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_PREFIX_PATH="$prefix" >"$work/configure.log" || { cat "$work/configure.log"; exit 1; }
cmake --build "$work/cmake" >"$work/build.log" || { cat "$work/build.log"; exit 1; }
"$work/cmake/consumer" "$work/consumer.nc"
"$python" -c "import netCDF4, sys; d = netCDF4.Dataset(sys.argv[1]); assert 'added_mass' in d.variables" \
          "$work/consumer.nc"

export PKG_CONFIG_PATH=$prefix/$libdir/pkgconfig
c++ -std=c++20 "$source/tests/consumer/pkgconfig.cpp" -o "$work/pc" $(pkg-config --cflags --libs seabem)
"$work/pc"

PYTHONPATH=$prefix/$pydir "$python" -c "
import seabem, sys
assert seabem.__file__.startswith(sys.argv[1]), seabem.__file__
box = seabem.generate('box', length=2.0, breadth=1.0, draft=0.5)
assert abs(box.hydrostatics()['volume'] - 1.0) < 1e-12
print(seabem.build_id(), 'imported from the prefix')" "$prefix"
"$prefix/bin/seabem" --version
