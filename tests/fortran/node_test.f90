! A solver written in Fortran describes one hexahedron through the module `strata`, using
! only the node and Blueprint functions: coordinates read in place from its 3 x 8 array
! (x, y and z as strided sections), connectivity and fields from its own arrays, the state
! as scalars and the options as JSON; then reads them back and verifies the mesh. Stops
! with 1, printing strata_last_error(), at the first thing that does not behave as
! strata.h documents; prints "node_test: ok" otherwise.
program node_test
  use, intrinsic :: iso_c_binding
  use strata
  implicit none

  real(c_double), target :: coords(3, 8)
  integer(c_int32_t), target :: hexes(8)
  real(c_float), target :: temperature(8)
  real(c_double), target :: pressure(1)
  type(c_ptr) :: mesh, options, info
  integer(c_int64_t) :: cycle
  real(c_double) :: time
  character(len=:), allocatable :: text, json
  character(len=16) :: padded
  integer :: i

  ! The unit cube, in VTK's hexahedron order.
  coords = reshape([0d0, 0d0, 0d0, 1d0, 0d0, 0d0, 1d0, 1d0, 0d0, 0d0, 1d0, 0d0, &
                    0d0, 0d0, 1d0, 1d0, 0d0, 1d0, 1d0, 1d0, 1d0, 0d0, 1d0, 1d0], [3, 8])
  hexes = [(i, i = 0, 7)]
  temperature = [(real(i, c_float), i = 1, 8)]
  pressure = 0.5d0

  mesh = strata_node_create()
  if (.not. c_associated(mesh)) call fail("strata_node_create")
  call check(strata_node_set_path_int64(mesh, "state/cycle", 100_c_int64_t), "set state/cycle")
  call check(strata_node_set_path_float64(mesh, "state/time", 2.5d0), "set state/time")
  padded = "explicit"  ! (a blank-padded variable: the blanks are not part of the value)
  call check(strata_node_set_path_char8_str(mesh, "coordsets/coords/type", padded), "set coordset type")
  call check(strata_node_set_path_external_float64_ptr(mesh, "coordsets/coords/values/x", coords(1, :)), "set x")
  call check(strata_node_set_path_external_float64_ptr(mesh, "coordsets/coords/values/y", coords(2, :)), "set y")
  ! z through the detailed form: offset 16 bytes from coords(1, 1), stride 24 bytes.
  call check(strata_node_set_path_external_float64_ptr_detailed(mesh, "coordsets/coords/values/z", coords, &
             8_c_size_t, 16_c_size_t, 24_c_size_t), "set z")
  call check(strata_node_set_path_char8_str(mesh, "topologies/mesh/type", "unstructured"), "set topology type")
  call check(strata_node_set_path_char8_str(mesh, "topologies/mesh/coordset", "coords"), "set topology coordset")
  call check(strata_node_set_path_char8_str(mesh, "topologies/mesh/elements/shape", "hex"), "set shape")
  call check(strata_node_set_path_external_int32_ptr(mesh, "topologies/mesh/elements/connectivity", hexes), &
             "set connectivity")
  call check(strata_node_set_path_char8_str(mesh, "fields/temperature/association", "vertex"), "set association")
  call check(strata_node_set_path_char8_str(mesh, "fields/temperature/topology", "mesh"), "set field topology")
  call check(strata_node_set_path_external_float32_ptr(mesh, "fields/temperature/values", temperature), &
             "set temperature")
  call check(strata_node_set_path_char8_str(mesh, "fields/pressure/association", "element"), "set association")
  call check(strata_node_set_path_char8_str(mesh, "fields/pressure/topology", "mesh"), "set field topology")
  call check(strata_node_set_path_external_float64_ptr(mesh, "fields/pressure/values", pressure), "set pressure")
  call check(strata_node_set_path_int32(mesh, "state/domain_id", 3), "set state/domain_id")

  ! Read back: scalars, strings, and paths that are and are not there.
  call check(strata_node_fetch_path_as_int64(mesh, "state/cycle", cycle), "fetch state/cycle")
  if (cycle /= 100) call fail("state/cycle is not 100")
  call check(strata_node_fetch_path_as_float64(mesh, "state/time", time), "fetch state/time")
  if (abs(time - 2.5d0) > epsilon(time)) call fail("state/time is not 2.5")
  call check(strata_node_fetch_path_as_int64(mesh, "state/domain_id", cycle), "fetch state/domain_id")
  if (cycle /= 3) call fail("state/domain_id is not 3")
  call check(strata_node_fetch_path_as_char8_str(mesh, "coordsets/coords/type", text), "fetch coordset type")
  if (text /= "explicit" .or. len(text) /= 8) call fail("coordsets/coords/type is '" // text // "'")
  if (strata_node_has_path(mesh, "fields/pressure/values") /= 1) call fail("has_path fields/pressure/values")
  if (strata_node_has_path(mesh, "fields/velocity") /= 0) call fail("has_path fields/velocity")
  if (strata_node_fetch_path_as_int64(mesh, "state/missing", cycle) /= STRATA_ERROR_INPUT) &
      call fail("fetching a missing path did not fail")
  if (index(strata_last_error(), "state/missing: missing") == 0) call fail("the error does not name state/missing")

  ! Zero copy: the tree reads the solver's arrays as they are now, strided sections included.
  coords(1, 7) = 1.25d0
  call check(strata_node_to_json(mesh, -1, json), "to_json")
  if (index(json, '"x":[0.0,1.0,1.0,0.0,0.0,1.0,1.25,0.0]') == 0) call fail("x is not read in place: " // json)
  coords(1, 7) = 1d0

  ! The mesh converts; the summary says so.
  call check(strata_blueprint_verify(mesh), "blueprint_verify")
  call check(strata_blueprint_verify(mesh, "mesh"), "blueprint_verify mesh")
  info = strata_node_create()
  call check(strata_blueprint_verify_info(mesh, "", info), "blueprint_verify_info")
  call check(strata_node_fetch_path_as_int64(info, "valid", cycle), "fetch info/valid")
  if (cycle /= 1) call fail("info/valid is not 1")
  call check(strata_node_fetch_path_as_char8_str(info, "message", text), "fetch info/message")
  print '(a)', "verified: " // text

  ! A field with too few values is rejected, naming its path.
  call check(strata_node_set_path_external_float32_ptr(mesh, "fields/temperature/values", temperature(1:7)), &
             "set a short temperature")
  if (strata_blueprint_verify(mesh) /= STRATA_ERROR_INPUT) call fail("a short field verified")
  if (index(strata_last_error(), "fields/temperature/values: 7 values for 8 vertices") == 0) &
      call fail("the error does not name fields/temperature/values")
  print '(a)', "rejected: " // strata_last_error()
  if (strata_status_string(STRATA_ERROR_INPUT) /= "STRATA_ERROR_INPUT") call fail("strata_status_string")
  call check(strata_node_remove_path(mesh, "fields/temperature"), "remove fields/temperature")
  call check(strata_blueprint_verify(mesh), "blueprint_verify without temperature")

  ! JSON: options as a Session would take them; bad JSON names line and column.
  options = strata_node_create()
  call check(strata_node_parse_json(options, '{"default_dir": "out", "threads": 2, "scenes": {"s1": ' // &
             '{"plots": {"p1": {"type": "pseudocolor", "field": "temperature"}}}}}'), "parse_json")
  call check(strata_node_fetch_path_as_char8_str(options, "scenes/s1/plots/p1/type", text), &
             "fetch the plot type")
  if (text /= "pseudocolor") call fail("the plot type is '" // text // "'")
  call check(strata_node_fetch_path_as_int64(options, "threads", cycle), "fetch threads")
  if (cycle /= 2) call fail("threads is not 2")
  if (strata_node_parse_json(options, '{"default_dir": }') /= STRATA_ERROR_INPUT) call fail("bad JSON parsed")
  if (index(strata_last_error(), "line 1") == 0) call fail("the JSON error names no line: " // strata_last_error())
  call check(strata_node_fetch_path_as_int64(options, "threads", cycle), "options unchanged after bad JSON")

  call strata_node_destroy(options)
  call strata_node_destroy(info)
  call strata_node_destroy(mesh)
  ! (The main program's allocatables live to the end otherwise, which LeakSanitizer reports.)
  deallocate(text, json)
  print '(a)', "node_test: ok"

contains

  subroutine check(status, what)
    integer, intent(in) :: status
    character(*), intent(in) :: what
    if (status /= STRATA_OK) call fail(what // ": " // strata_status_string(status))
  end subroutine

  subroutine fail(what)
    character(*), intent(in) :: what
    print '(a)', "node_test: " // what
    print '(a)', "  strata_last_error(): " // strata_last_error()
    stop 1
  end subroutine

end program node_test
