#!/usr/bin/env bash
# A serial strata from the same source: a second build tree configured with MPI and the
# partitioners off (docs/insitu.md, "Building"), then used as a user would use it:
#  1. configure and build the libraries and the `strata` CLI (the compiler, flags and ccache
#     of the build that runs this test, so the layers before parallel/, whose compile lines
#     are the same, come from ccache; the layers that differ, parallel/, insitu/ and the
#     CLI, at -O0: this test checks what they do, and CI time is short);
#  2. no object references MPI (nm: no undefined MPI_ or ompi_ symbol), and nothing links it;
#  3. the CLI: generate, render to a PNG; `partition --method metis` refuses, naming the
#     method and the option, and `--method blocks` works; started as one of 2 ranks, it
#     refuses to run;
#  4. cmake --install; the installed config records the parts (strata_HAS_MPI is OFF) and
#     strata.pc names no MPI; then the C solver without MPI (which also checks that a session
#     given mpi_comm is refused) and the C++ solver of docs/insitu.md, built with
#     find_package, run on one process.
# The tree is a sibling of the calling build (BUILD-serial): at the same depth below the
# source, ccache's relative paths (CCACHE_BASEDIR) are the same. It is kept between runs, so
# a second run only checks that nothing is out of date.
#   serial_test.sh BUILD_DIR SOURCE_DIR CMAKE C_COMPILER CXX_COMPILER BUILD_TYPE CXX_FLAGS WERROR EXODUS
set -euo pipefail
build=$1 source=$2 cmake=$3 cc=$4 cxx=$5 build_type=$6 cxx_flags=$7 werror=$8 exodus=$9
serial=${build%/}-serial
step() { echo "== $*"; }
fail() { echo "serial_test: $*" >&2; exit 1; }
jobs=${STRATA_SERIAL_JOBS:-2}

step "configure $serial (STRATA_MPI=OFF STRATA_PARTITIONERS=OFF)"
"$cmake" -S "$source" -B "$serial" -G Ninja -DCMAKE_BUILD_TYPE="$build_type" \
         "-DCMAKE_CXX_FLAGS_${build_type^^}=$cxx_flags" "-DCMAKE_C_COMPILER=$cc" "-DCMAKE_CXX_COMPILER=$cxx" \
         -DSTRATA_WERROR="$werror" -DSTRATA_EXODUS="$exodus" -DSTRATA_MPI=OFF -DSTRATA_PARTITIONERS=OFF \
         -DSTRATA_TESTS=OFF -DSTRATA_BENCH=OFF -DSTRATA_FORTRAN=OFF -DSTRATA_UPPER_OPTIMIZE=-O0 \
         >"$serial.configure.log" 2>&1 ||
  { cat "$serial.configure.log"; fail "configure failed"; }
grep -q "^STRATA_MPI:BOOL=OFF" "$serial/CMakeCache.txt" || fail "STRATA_MPI is not OFF in $serial"

step "build the libraries and the strata CLI"
"$cmake" --build "$serial" --target strata_cli -- -j "$jobs" >"$serial.build.log" 2>&1 ||
  { tail -50 "$serial.build.log"; fail "build failed"; }

step "no MPI: no mpi.h, no MPI symbol, no MPI library"
if ninja -C "$serial" -t deps | grep -E "/mpi\.h$"; then fail "a source includes mpi.h"; fi
for object in "$serial"/libstrata_*.a "$serial/bin/strata"; do
  if nm -u -C "$object" 2>/dev/null | grep -E " (MPI_|PMPI_|ompi_)" | head -3 | grep -q .; then
    nm -u "$object" | grep -E " (MPI_|PMPI_|ompi_)" | head -5
    fail "$object references MPI"
  fi
done
# (What strata itself links: Debian's Exodus II library reaches MPI through netCDF and HDF5,
# which STRATA_EXODUS=OFF leaves out too.)
if readelf -d "$serial/bin/strata" | grep NEEDED | grep -E "libmpi|libopen-(pal|rte)|libpmix|metis|scotch"; then
  fail "strata links MPI or a partitioner"
fi

strata=$serial/bin/strata
work=$serial/serial-test
rm -rf "$work" && mkdir -p "$work"
step "strata generate, render, partition"
"$strata" generate box --n 6 -o "$work/box.vtu" >/dev/null
"$strata" render "$work/box.vtu" --color-by gauss --size 160x120 -o "$work/box.png" >/dev/null
[[ -s $work/box.png ]] || fail "render wrote no image"
[[ $(head -c 8 "$work/box.png" | od -An -tx1 | tr -d ' \n') == 89504e470d0a1a0a ]] || fail "box.png is not a PNG"
status=0
"$strata" partition "$work/box.vtu" -n 2 --method metis -o "$work/metis.pvtu" 2>"$work/metis.err" || status=$?
[[ $status -eq 2 ]] || fail "partition --method metis: exit status $status, expected 2"
grep -q "method 'metis' needs METIS.*STRATA_PARTITIONERS=OFF" "$work/metis.err" ||
  { cat "$work/metis.err"; fail "partition --method metis: not the expected message"; }
# As one of several ranks of mpiexec (its environment, as Open MPI sets it) it refuses to run.
status=0
OMPI_COMM_WORLD_SIZE=2 "$strata" info "$work/box.vtu" 2>"$work/ranks.err" >/dev/null || status=$?
[[ $status -eq 2 ]] && grep -q "built without MPI (STRATA_MPI=OFF): it cannot run on 2 ranks" "$work/ranks.err" ||
  { cat "$work/ranks.err"; fail "under mpiexec -n 2: exit status $status, expected 2 and the message"; }
"$strata" partition "$work/box.vtu" -n 2 --method blocks -o "$work/blocks.pvtu" >/dev/null
[[ -f $work/blocks.pvtu ]] || fail "partition --method blocks wrote nothing"

step "install; the config and strata.pc need no MPI"
prefix=$serial/prefix
rm -rf "$prefix"
"$cmake" --install "$serial" --prefix "$prefix" >"$work/install.log"
grep -q "set(strata_HAS_MPI OFF)" "$prefix/lib/cmake/strata/strata-config.cmake" || fail "strata_HAS_MPI is not OFF"
grep -q "set(strata_HAS_PARTITIONERS OFF)" "$prefix/lib/cmake/strata/strata-config.cmake" ||
  fail "strata_HAS_PARTITIONERS is not OFF"
! grep -Eiq "mpi|metis|scotch" <(grep -v STRATA_WITHOUT_MPI "$prefix/lib/pkgconfig/strata.pc") ||
  { cat "$prefix/lib/pkgconfig/strata.pc"; fail "strata.pc names MPI or a partitioner"; }

step "the C and C++ solvers without MPI, from the installed package"
# (The consumer tree is kept too, at a fixed path, so its compiles also come from ccache.)
"$cmake" -S "$source/tests/package/consumer" -B "$serial/consumer" -G Ninja -DCMAKE_BUILD_TYPE=Release \
         "-DCMAKE_PREFIX_PATH=$prefix" "-DCMAKE_C_COMPILER=$cc" "-DCMAKE_CXX_COMPILER=$cxx" \
         "-DSTRATA_DOC_EXAMPLES=$build/tests/docs/examples" -DCMAKE_C_COMPILER_LAUNCHER=ccache \
         -DCMAKE_CXX_COMPILER_LAUNCHER=ccache >"$work/consumer.log" 2>&1 || { cat "$work/consumer.log"; fail "consumer configure"; }
"$cmake" --build "$serial/consumer" --target c_serial_session cpp_session -- -j "$jobs" >>"$work/consumer.log" 2>&1 ||
  { tail -40 "$work/consumer.log"; fail "consumer build"; }
(cd "$work" && "$serial/consumer/c_serial_session" "$work/c_out" --expect-no-mpi)
(cd "$work" && "$serial/consumer/cpp_session")
[[ -s $work/insitu_out/temperature_02.png ]] || fail "the C++ solver wrote no image"
step "ok"
