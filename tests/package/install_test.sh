#!/usr/bin/env bash
# Installs a build of strata to a temporary prefix and uses it from outside the tree, as
# docs/install.md tells a user to, then runs what it built:
#  (a) C with CMake (find_package)    tests/c_api/node_example.c    consumer/CMakeLists.txt
#  (b) C with pkg-config and cc       the same file
#  (c) C++ with CMake and pkg-config  tests/package/example.cpp     (strata.h and insitu/node.hpp)
#  (d) Fortran with pkg-config        tests/fortran/node_test.f90   (and with CMake, in the project of (a))
#  (e) the Session from the package: the C solver of docs/insitu.md (tests/c_api/session_example.c)
#      and the Fortran one (tests/fortran/heat_example.f90) under mpiexec -n 2, the C++ one of
#      docs/insitu.md, all built with find_package in the project of (a)
# Everything it writes is under one mktemp directory, removed at the end (kept on failure
# when STRATA_KEEP_TMP=1).
#   install_test.sh BUILD_DIR SOURCE_DIR CMAKE C_COMPILER CXX_COMPILER [FORTRAN_COMPILER]
set -euo pipefail
build=$1 source=$2 cmake=$3 cc=$4 cxx=$5 fc=${6:-}
tmp=$(mktemp -d "${TMPDIR:-/tmp}/strata-install-test.XXXXXX")
cleanup() { if [[ $? -ne 0 && "${STRATA_KEEP_TMP:-}" == 1 ]]; then echo "kept $tmp"; else rm -rf "$tmp"; fi; }
trap cleanup EXIT
prefix=$tmp/prefix
step() { echo "== $*"; }

step "cmake --install $build --prefix $prefix"
"$cmake" --install "$build" --prefix "$prefix" >"$tmp/install.log"
for file in include/strata/strata.h include/strata/detail/insitu/node.hpp lib/libstrata_core.a lib/libstrata_insitu.a \
            lib/cmake/strata/strata-config.cmake lib/cmake/strata/strata-config-version.cmake lib/pkgconfig/strata.pc; do
  [[ -f $prefix/$file ]] || { echo "not installed: $file"; exit 1; }
done
if [[ -n $fc ]]; then
  [[ -f $prefix/include/strata/fortran/strata.mod && -f $prefix/lib/libstrata_fortran.a ]] || { echo "no Fortran module installed"; exit 1; }
fi

step "(a, c) find_package(strata) from a CMake project: C and C++${fc:+, and Fortran}"
fortran_args=()
[[ -n $fc ]] && fortran_args=(-DSTRATA_EXAMPLE_FORTRAN=ON "-DCMAKE_Fortran_COMPILER=$fc")
"$cmake" -S "$source/tests/package/consumer" -B "$tmp/consumer" -G Ninja -DCMAKE_BUILD_TYPE=Release \
         "-DCMAKE_PREFIX_PATH=$prefix" "-DCMAKE_C_COMPILER=$cc" "-DCMAKE_CXX_COMPILER=$cxx" "${fortran_args[@]}" \
         "-DSTRATA_DOC_EXAMPLES=$build/tests/docs/examples" \
         >"$tmp/consumer.log" || { cat "$tmp/consumer.log"; exit 1; }
"$cmake" --build "$tmp/consumer" >>"$tmp/consumer.log" || { cat "$tmp/consumer.log"; exit 1; }
"$tmp/consumer/c_example"
"$tmp/consumer/cpp_example"
[[ -n $fc ]] && "$tmp/consumer/fortran_example"
step "(e) the Session from the package: C and Fortran solvers on 2 ranks, C++ on one"
mpiexec -n 2 --oversubscribe --timeout 120 "$tmp/consumer/c_session" "$tmp/c_session_out" >/dev/null
[[ -f $tmp/c_session_out/heat_0010.png && -f $tmp/c_session_out/heat.pvd ]] || { echo "c_session wrote no images"; exit 1; }
if [[ -f $tmp/consumer/cpp_session ]]; then (cd "$tmp" && "$tmp/consumer/cpp_session"); fi
if [[ -n $fc ]]; then
  mpiexec -n 2 --oversubscribe --timeout 120 "$tmp/consumer/fortran_session" "$tmp/fortran_session_out" >/dev/null
  [[ -f $tmp/fortran_session_out/step_0003.png ]] || { echo "fortran_session wrote no images"; exit 1; }
fi

export PKG_CONFIG_PATH=$prefix/lib/pkgconfig
step "(b) $cc -std=c11 node_example.c \$(pkg-config --cflags --libs strata)"
# shellcheck disable=SC2046  # (the flags are words)
"$cc" -std=c11 -Wall -Wextra -pedantic -Werror "$source/tests/c_api/node_example.c" -o "$tmp/c_example_pc" \
      $(pkg-config --cflags --libs strata)
"$tmp/c_example_pc"
step "(c) $cxx -std=c++20 example.cpp \$(pkg-config --cflags --libs strata)"
# shellcheck disable=SC2046
"$cxx" -std=c++20 "$source/tests/package/example.cpp" -o "$tmp/cpp_example_pc" $(pkg-config --cflags --libs strata)
"$tmp/cpp_example_pc"

if [[ -n $fc ]]; then
  step "(d) $fc node_test.f90 \$(pkg-config --cflags --libs strata-fortran)"
  # shellcheck disable=SC2046
  "$fc" -Wall -Werror "$source/tests/fortran/node_test.f90" -o "$tmp/fortran_example_pc" -J "$tmp" \
        $(pkg-config --cflags --libs strata-fortran)
  "$tmp/fortran_example_pc"
fi
step "ok"
