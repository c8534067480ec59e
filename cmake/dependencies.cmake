# Every dependency is a Debian package installed by scripts/setup.
find_package(TBB REQUIRED)
find_package(fmt REQUIRED)
find_package(ZLIB REQUIRED)
# io/: libdeflate inflates VTK's whole-buffer zlib blocks (each states its inflated size) 2-3x
# faster than zlib; zlib stays for streaming. No CMake package in Debian 12: found by name.
find_path(LIBDEFLATE_INCLUDE_DIR libdeflate.h REQUIRED)
find_library(LIBDEFLATE_LIBRARY deflate REQUIRED)
add_library(strata_libdeflate INTERFACE)
target_link_libraries(strata_libdeflate INTERFACE ${LIBDEFLATE_LIBRARY})
target_include_directories(strata_libdeflate INTERFACE ${LIBDEFLATE_INCLUDE_DIR})
find_package(PNG REQUIRED)
find_package(Freetype REQUIRED)  # text in render/font (annotations)
find_package(pugixml REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
# parallel/: Open MPI (the distributed engine), METIS (serial k-way) and PT-Scotch (distributed
# graphs), from Debian. Each part is optional (docs/insitu.md, "Building"): on where found.
# STRATA_MPI=OFF gives a serial library (every job is one rank, no mpi.h anywhere);
# STRATA_PARTITIONERS=OFF drops the METIS and PT-Scotch methods (shell and blocks remain);
# PT-Scotch needs MPI as well, so without MPI the partitioners are METIS alone.
if(STRATA_FORTRAN)  # (MPI_Fortran: the Fortran tests `use mpi`; the module itself does not)
  set(strata_mpi_components C Fortran)
else()
  set(strata_mpi_components C)
endif()
if(NOT DEFINED STRATA_MPI OR STRATA_MPI)
  find_package(MPI COMPONENTS ${strata_mpi_components})
  find_program(MPIEXEC_PROGRAM mpiexec)
endif()
if(MPI_C_FOUND AND MPIEXEC_PROGRAM AND (NOT STRATA_FORTRAN OR MPI_Fortran_FOUND))
  set(strata_mpi_default ON)
else()
  set(strata_mpi_default OFF)
endif()
option(STRATA_MPI "Build the distributed engine over MPI (Open MPI: libopenmpi-dev); OFF: a serial library"
       ${strata_mpi_default})
if(STRATA_MPI AND NOT strata_mpi_default)
  message(FATAL_ERROR "STRATA_MPI is ON, but MPI (${strata_mpi_components}) or mpiexec was not found (Debian: "
                      "libopenmpi-dev, openmpi-bin); install it, or configure with -DSTRATA_MPI=OFF for a serial "
                      "library")
endif()

find_path(METIS_INCLUDE_DIR metis.h)
find_library(METIS_LIBRARY metis)
set(strata_partitioner_paths METIS_INCLUDE_DIR METIS_LIBRARY)
if(STRATA_MPI)  # PT-Scotch is an MPI library
  find_path(PTSCOTCH_INCLUDE_DIR ptscotch.h PATH_SUFFIXES scotch)
  find_library(PTSCOTCH_LIBRARY ptscotch)
  find_library(PTSCOTCHERR_LIBRARY ptscotcherr)
  find_library(SCOTCH_LIBRARY scotch)
  find_library(SCOTCHERR_LIBRARY scotcherr)
  list(APPEND strata_partitioner_paths PTSCOTCH_INCLUDE_DIR PTSCOTCH_LIBRARY PTSCOTCHERR_LIBRARY SCOTCH_LIBRARY
       SCOTCHERR_LIBRARY)
endif()
set(strata_partitioners_default ON)
set(strata_partitioners_missing)
foreach(path IN LISTS strata_partitioner_paths)
  if(NOT ${path})
    set(strata_partitioners_default OFF)
    list(APPEND strata_partitioners_missing ${path})
  endif()
endforeach()
option(STRATA_PARTITIONERS "Partition with METIS and (with MPI) PT-Scotch (libmetis-dev, libptscotch-dev)"
       ${strata_partitioners_default})
if(STRATA_PARTITIONERS AND NOT strata_partitioners_default)
  message(FATAL_ERROR "STRATA_PARTITIONERS is ON, but not found: ${strata_partitioners_missing} (Debian: "
                      "libmetis-dev, libptscotch-dev); install them, or configure with -DSTRATA_PARTITIONERS=OFF "
                      "(the shell and blocks methods need neither)")
endif()
add_library(strata_partitioners INTERFACE)
if(STRATA_PARTITIONERS)
  # (Only the partitioners found above: without MPI the PT-Scotch ones are empty.)
  target_link_libraries(strata_partitioners INTERFACE ${METIS_LIBRARY} ${PTSCOTCH_LIBRARY} ${PTSCOTCHERR_LIBRARY}
                        ${SCOTCH_LIBRARY} ${SCOTCHERR_LIBRARY})
  target_include_directories(strata_partitioners INTERFACE ${METIS_INCLUDE_DIR} ${PTSCOTCH_INCLUDE_DIR})
endif()
# io/: Exodus II through Sandia's C library over netCDF (Debian libexodusii-dev). Optional: on
# where found; without it io::read_mesh refuses Exodus files, saying so.
find_path(EXODUS_INCLUDE_DIR exodusII.h)
find_library(EXODUS_LIBRARY exoIIv2c)
if(EXODUS_INCLUDE_DIR AND EXODUS_LIBRARY)
  set(strata_exodus_default ON)
else()
  set(strata_exodus_default OFF)
endif()
option(STRATA_EXODUS "Read Exodus II files (libexodusii-dev)" ${strata_exodus_default})
if(STRATA_EXODUS)
  if(NOT EXODUS_INCLUDE_DIR OR NOT EXODUS_LIBRARY)
    message(FATAL_ERROR "STRATA_EXODUS needs exodusII.h and libexoIIv2c (Debian: libexodusii-dev)")
  endif()
  add_library(strata_exodus INTERFACE)
  target_link_libraries(strata_exodus INTERFACE ${EXODUS_LIBRARY})
  target_include_directories(strata_exodus INTERFACE ${EXODUS_INCLUDE_DIR})
endif()
if(STRATA_TESTS)
  find_package(GTest REQUIRED)
endif()
