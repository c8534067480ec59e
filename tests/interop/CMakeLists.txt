# Tests of strata against its peers (VTK's readers and writers through python3-vtk9).
add_test(NAME interop_vtu COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/vtu_interop.py
                                  --strata $<TARGET_FILE:strata_cli> --workdir ${CMAKE_CURRENT_BINARY_DIR}/vtu)
# (COST: the longest tests start first, so that no single one is left running on one core at the end.)
set_tests_properties(interop_vtu PROPERTIES LABELS interop TIMEOUT 600 COST 30)

# Parallel .pvtu files: VTK's vtkXMLPUnstructuredGridWriter pieces read by strata, and the
# pieces `strata convert --pieces` writes read by vtkXMLPUnstructuredGridReader.
add_test(NAME interop_pvtu COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/pvtu_interop.py
                                   --strata $<TARGET_FILE:strata_cli> --workdir ${CMAKE_CURRENT_BINARY_DIR}/pvtu)
set_tests_properties(interop_pvtu PROPERTIES LABELS interop TIMEOUT 600)

# Legacy .vtk files written by VTK's vtkUnstructuredGridWriter, and Gmsh's own .msh files.
add_test(NAME interop_legacy_vtk COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/legacy_vtk_interop.py
                                         --strata $<TARGET_FILE:strata_cli>)
add_test(NAME interop_gmsh COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/gmsh_interop.py
                                   --strata $<TARGET_FILE:strata_cli>)
set_tests_properties(interop_legacy_vtk interop_gmsh PROPERTIES LABELS interop TIMEOUT 600)

# Filters against VTK's contour and cutter on the same grids (areas within 0.1 %).
add_test(NAME interop_filters_vtk COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/filters_vtk.py
                                          --strata $<TARGET_FILE:strata_cli> --workdir ${CMAKE_CURRENT_BINARY_DIR}/filters)
set_tests_properties(interop_filters_vtk PROPERTIES LABELS interop TIMEOUT 900)

# strata render against VTK on Mesa llvmpipe under xvfb-run: coverage masks agree in 99 % of pixels.
add_test(NAME interop_render_vtk COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/render_vtk.py
                                         --strata $<TARGET_FILE:strata_cli> --workdir ${CMAKE_CURRENT_BINARY_DIR}/render)
set_tests_properties(interop_render_vtk PROPERTIES LABELS interop TIMEOUT 600)

# Field filters against VTK's: cell/point recentering, warp by vector; the calculator against NumPy.
add_test(NAME interop_derive_vtk COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/derive_vtk.py
                                         --strata $<TARGET_FILE:strata_cli> --workdir ${CMAKE_CURRENT_BINARY_DIR}/derive)
set_tests_properties(interop_derive_vtk PROPERTIES LABELS interop TIMEOUT 600)

# Exodus II files written with the Exodus library (ctypes) read by strata and by VTK's
# vtkExodusIIReader: counts, field names and ranges, boundary areas within 0.5 %.
if(STRATA_EXODUS)
  add_test(NAME interop_exodus COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/exodus_interop.py
                                       --strata $<TARGET_FILE:strata_cli>)
  set_tests_properties(interop_exodus PROPERTIES LABELS interop TIMEOUT 300)
  # Node sets and side sets as cells (counts, points, areas equal to vtkExodusIIReader's with
  # its sets on), malformed sets, and --all-steps series that VTK reads back.
  add_test(NAME interop_exodus_sets COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/exodus_sets_interop.py
                                            --strata $<TARGET_FILE:strata_cli>)
  set_tests_properties(interop_exodus_sets PROPERTIES LABELS interop TIMEOUT 300)
endif()

# Quadratic cells (VTK types 21-29), 5- and 6-sided prisms and polyhedra made with VTK (and
# Exodus HEX20/HEX27/TETRA10 blocks, also at level 2) against VTK's nonlinear subdivision level 1: counts, field
# ranges, boundary and contour areas within 1 % (curved) and 0.5 % (straight); malformed
# cells exit 2 naming the file and the cell.
set(STRATA_NONLINEAR_INTEROP_ARGS)
if(NOT STRATA_EXODUS)
  list(APPEND STRATA_NONLINEAR_INTEROP_ARGS --no-exodus)
endif()
add_test(NAME interop_nonlinear COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/nonlinear_interop.py
                                        --strata $<TARGET_FILE:strata_cli> --workdir ${CMAKE_CURRENT_BINARY_DIR}/nonlinear
                                        ${STRATA_NONLINEAR_INTEROP_ARGS})
set_tests_properties(interop_nonlinear PROPERTIES LABELS interop TIMEOUT 300)

# Lagrange cells (VTK types 68-73, HigherOrderDegrees), the biquadratic-quadratic hexahedron
# (33) and subdivision levels 2-4 made with VTK, against VTK's surface at the same level and
# the analytic areas of a spherical shell mapped by Lagrange hexahedra of orders 2 and 3;
# bad cells exit 2 naming the file and the cell. In three parts, to keep each short.
foreach(part IN ITEMS blocks sphere levels)
  add_test(NAME interop_lagrange_${part}
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/lagrange_interop.py --strata $<TARGET_FILE:strata_cli>
                   --workdir ${CMAKE_CURRENT_BINARY_DIR}/lagrange_${part} --part ${part})
  set_tests_properties(interop_lagrange_${part} PROPERTIES LABELS interop TIMEOUT 300)
endforeach()

# VTK's structured datasets (.vti/.vts/.vtr, their parallel forms and legacy forms), .vtm
# multiblocks, .pvd series and image voxels, written by VTK and read by strata: counts,
# arrays and ranges equal VTK's, boundary areas within 0.5 %, bad files exit 2.
add_test(NAME interop_structured COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/structured_interop.py
                                         --strata $<TARGET_FILE:strata_cli>)
set_tests_properties(interop_structured PROPERTIES LABELS interop TIMEOUT 300)
