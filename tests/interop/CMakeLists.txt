
# Legacy .vtk files written by VTK's vtkUnstructuredGridWriter, and Gmsh's own .msh files.
add_test(NAME interop_legacy_vtk COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/legacy_vtk_interop.py
                                         --strata $<TARGET_FILE:strata_cli>)
add_test(NAME interop_gmsh COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/gmsh_interop.py
                                   --strata $<TARGET_FILE:strata_cli>)
set_tests_properties(interop_legacy_vtk interop_gmsh PROPERTIES LABELS interop TIMEOUT 600)
