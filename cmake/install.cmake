# `cmake --install`: what a solver outside this tree needs to compile and link against strata
# (docs/install.md). Layout under the prefix:
#   include/strata/strata.h, strata.hpp (when present), strata.f90   the public API
#   include/strata/detail/<layer>/*.hpp   src/'s headers, which strata.hpp includes; internal:
#                                         they may change in any release
#   include/strata/fortran/strata.mod     the compiled Fortran module (gfortran's format)
#   lib/libstrata_<layer>.a, libstrata_fortran.a
#   lib/cmake/strata/                     find_package(strata): strata::strata, strata::fortran
#   lib/pkgconfig/strata.pc, strata-fortran.pc
# Only static libraries are built, so every link line names each layer's dependencies:
# CMake's exported targets carry the private ones as $<LINK_ONLY:...>, and strata.pc puts them
# all in Libs (plain `pkg-config --libs strata` links a program; --static adds nothing).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(STRATA_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/strata)
set(strata_installed_targets ${STRATA_LIBRARIES} strata)
if(STRATA_FORTRAN)
  list(APPEND strata_installed_targets strata_fortran)
endif()
install(TARGETS ${strata_installed_targets} EXPORT strata-targets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(EXPORT strata-targets NAMESPACE strata:: DESTINATION ${STRATA_INSTALL_CMAKEDIR})

# The public headers: whatever include/strata/ holds (strata.h, strata.hpp, strata.f90).
file(GLOB strata_public_headers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/include/strata/*)
install(FILES ${strata_public_headers} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/strata)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/src/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/strata/detail
        FILES_MATCHING PATTERN "*.hpp" PATTERN "*_test_support.hpp" EXCLUDE PATTERN "test_*.hpp" EXCLUDE
        PATTERN "testdata" EXCLUDE)
if(STRATA_FORTRAN)
  install(FILES ${CMAKE_BINARY_DIR}/fortran/strata.mod DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/strata/fortran)
endif()

# find_package(strata): the config finds the dependencies again (find_dependency), the
# partitioners as strata::partitioners, then includes the exported targets. It records the
# optional parts the build had (strata_HAS_MPI, strata_HAS_PARTITIONERS) and needs only those.
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/strata-config.cmake.in
                              ${CMAKE_BINARY_DIR}/strata-config.cmake INSTALL_DESTINATION ${STRATA_INSTALL_CMAKEDIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/strata-config-version.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/strata-config.cmake ${CMAKE_BINARY_DIR}/strata-config-version.cmake
        DESTINATION ${STRATA_INSTALL_CMAKEDIR})

# pkg-config: the prefix is found from the .pc file's own place (${pcfiledir}), so the
# installed tree can move. The layers in link order, then what they need: pkg-config packages
# (Requires) where Debian has them, MPI as FindMPI found it, the partitioners by path, and the
# C++ runtime for C and Fortran programs.
set(STRATA_PC_LIBS "-L\${libdir}")
set(EXODUS_LIBRARY_FOR_PC)  # (the io layer's Exodus II library, when built with it)
if(STRATA_EXODUS)
  set(EXODUS_LIBRARY_FOR_PC ${EXODUS_LIBRARY})
endif()
foreach(library IN LISTS STRATA_LIBRARIES)
  string(PREPEND STRATA_PC_LIBS_LAYERS "-l${library} ")  # (reversed: insitu first, core last)
endforeach()
string(APPEND STRATA_PC_LIBS " ${STRATA_PC_LIBS_LAYERS}")
# (Only the parts this build has: no MPI and no partitioners in a serial build without them.)
set(strata_pc_partitioners)
if(STRATA_PARTITIONERS)
  set(strata_pc_partitioners ${METIS_LIBRARY} ${PTSCOTCH_LIBRARY} ${PTSCOTCHERR_LIBRARY} ${SCOTCH_LIBRARY}
                             ${SCOTCHERR_LIBRARY})
endif()
set(strata_pc_mpi)
if(STRATA_MPI)
  set(strata_pc_mpi ${MPI_C_LIBRARIES})
endif()
foreach(library IN ITEMS ${EXODUS_LIBRARY_FOR_PC} ${strata_pc_partitioners} ${strata_pc_mpi})
  string(APPEND STRATA_PC_LIBS "${library} ")
endforeach()
string(APPEND STRATA_PC_LIBS "-lstdc++ -lm")
set(STRATA_PC_CFLAGS "-I\${includedir} -I\${includedir}/strata/detail")
if(STRATA_MPI)
  string(APPEND STRATA_PC_CFLAGS " -DOMPI_SKIP_MPICXX=1")
  foreach(directory IN LISTS MPI_C_INCLUDE_DIRS)
    string(APPEND STRATA_PC_CFLAGS " -I${directory}")
  endforeach()
else()
  string(APPEND STRATA_PC_CFLAGS " -DSTRATA_WITHOUT_MPI=1")
endif()
file(RELATIVE_PATH STRATA_PC_PREFIX /root/${CMAKE_INSTALL_LIBDIR}/pkgconfig /root)
string(REGEX REPLACE "/$" "" STRATA_PC_PREFIX "${STRATA_PC_PREFIX}")
configure_file(${CMAKE_CURRENT_LIST_DIR}/strata.pc.in ${CMAKE_BINARY_DIR}/strata.pc @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/strata.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
if(STRATA_FORTRAN)
  configure_file(${CMAKE_CURRENT_LIST_DIR}/strata-fortran.pc.in ${CMAKE_BINARY_DIR}/strata-fortran.pc @ONLY)
  install(FILES ${CMAKE_BINARY_DIR}/strata-fortran.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
endif()
