! strata.f90 — the Fortran module `strata`: strata's C API (strata.h) for Fortran solvers,
! over ISO_C_BINDING. The functions have the C API's names and meaning (strata.h documents
! each); what differs is only how Fortran passes things:
!  - handles (nodes, sessions) are type(c_ptr); c_null_ptr stands for NULL;
!  - functions that can fail are integer functions returning the C status (STRATA_OK = 0);
!    strata_last_error() then gives the message as an allocatable character;
!  - character(*) arguments are passed as C strings (trailing blanks dropped, NUL added), so
!    fixed-length character variables work as paths and values;
!  - strata_node_set_path_external_<type>_ptr(node, path, data) points a leaf at a Fortran
!    array without copying it: data must be a variable (not an expression, which would be a
!    temporary) that stays alive while strata reads it; an array section with a stride works
!    (coords(1, :) of a 3 x n array reads every x in place); a reversed section does not;
!  - MPI: the options node takes the solver's communicator as the integer handle Fortran's
!    `use mpi` gives (strata_node_set_path_int32(options, "mpi_comm", MPI_COMM_WORLD)).
! Integer arguments have the C kinds: c_int32_t (default integer with gfortran), c_int64_t
! (write 100_c_int64_t or int(n, c_int64_t)), c_size_t for counts, offsets and strides.
!
! This file is also installed (include/strata/strata.f90) so a program built with another
! Fortran compiler than the one that made strata.mod can compile the module itself.
module strata
  use, intrinsic :: iso_c_binding
  implicit none
  private

  ! Status codes (strata.h's strata_status).
  integer, parameter, public :: STRATA_OK = 0
  integer, parameter, public :: STRATA_ERROR_INVALID_ARGUMENT = 1
  integer, parameter, public :: STRATA_ERROR_INPUT = 2
  integer, parameter, public :: STRATA_ERROR_OUT_OF_MEMORY = 3
  integer, parameter, public :: STRATA_ERROR_INTERNAL = 4

  public :: strata_last_error, strata_status_string, strata_set_error_function
  public :: strata_node_create, strata_node_destroy, strata_node_parse_json
  public :: strata_node_set_path_char8_str, strata_node_set_path_int32, strata_node_set_path_int64
  public :: strata_node_set_path_float64
  public :: strata_node_set_path_external_float64_ptr, strata_node_set_path_external_float64_ptr_detailed
  public :: strata_node_set_path_external_float32_ptr, strata_node_set_path_external_float32_ptr_detailed
  public :: strata_node_set_path_external_int32_ptr, strata_node_set_path_external_int32_ptr_detailed
  public :: strata_node_set_path_external_int64_ptr, strata_node_set_path_external_int64_ptr_detailed
  public :: strata_node_has_path, strata_node_remove_path
  public :: strata_node_fetch_path_as_int64, strata_node_fetch_path_as_float64, strata_node_fetch_path_as_char8_str
  public :: strata_node_to_json, strata_node_print
  public :: strata_node_append, strata_node_fetch, strata_node_number_of_children, strata_node_child
  public :: strata_blueprint_verify, strata_blueprint_verify_info
  public :: strata_open, strata_publish, strata_execute, strata_close
  public :: strata_post_command, strata_poll, strata_run_state

  ! The C functions, under c_ names; the module's functions of the C names wrap them.
  interface
    function c_strata_last_error() result(message) bind(C, name="strata_last_error")
      import :: c_ptr
      type(c_ptr) :: message
    end function

    function c_strata_status_string(status) result(name) bind(C, name="strata_status_string")
      import :: c_ptr, c_int
      integer(c_int), value :: status
      type(c_ptr) :: name
    end function

    ! Installs a bind(C) subroutine (user_data, status, message), given as c_funloc(it);
    ! c_null_funptr removes it. The same as the C function.
    subroutine strata_set_error_function(function, user_data) bind(C, name="strata_set_error_function")
      import :: c_funptr, c_ptr
      type(c_funptr), value :: function
      type(c_ptr), value :: user_data
    end subroutine

    ! Creates an empty root node (c_null_ptr when out of memory). The same as the C function.
    function strata_node_create() result(node) bind(C, name="strata_node_create")
      import :: c_ptr
      type(c_ptr) :: node
    end function

    ! Destroys a root node and its children. The same as the C function.
    subroutine strata_node_destroy(node) bind(C, name="strata_node_destroy")
      import :: c_ptr
      type(c_ptr), value :: node
    end subroutine

    function c_strata_node_parse_json(node, json_text) result(status) bind(C, name="strata_node_parse_json")
      import :: c_ptr, c_char, c_int
      type(c_ptr), value :: node
      character(kind=c_char), dimension(*), intent(in) :: json_text
      integer(c_int) :: status
    end function

    function c_strata_node_set_path_char8_str(node, path, value) result(status) &
        bind(C, name="strata_node_set_path_char8_str")
      import :: c_ptr, c_char, c_int
      type(c_ptr), value :: node
      character(kind=c_char), dimension(*), intent(in) :: path, value
      integer(c_int) :: status
    end function

    function c_strata_node_set_path_int32(node, path, value) result(status) bind(C, name="strata_node_set_path_int32")
      import :: c_ptr, c_char, c_int, c_int32_t
      type(c_ptr), value :: node
      character(kind=c_char), dimension(*), intent(in) :: path
      integer(c_int32_t), value :: value
      integer(c_int) :: status
    end function

    function c_strata_node_set_path_int64(node, path, value) result(status) bind(C, name="strata_node_set_path_int64")
      import :: c_ptr, c_char, c_int, c_int64_t
      type(c_ptr), value :: node
      character(kind=c_char), dimension(*), intent(in) :: path
      integer(c_int64_t), value :: value
      integer(c_int) :: status
    end function

    function c_strata_node_set_path_float64(node, path, value) result(status) &
        bind(C, name="strata_node_set_path_float64")
      import :: c_ptr, c_char, c_int, c_double
      type(c_ptr), value :: node
      character(kind=c_char), dimension(*), intent(in) :: path
      real(c_double), value :: value
      integer(c_int) :: status
    end function

    ! The four external setters share one C shape: (node, path, data, count, offset, stride).
    function c_strata_node_set_path_external_float64_ptr_detailed(node, path, data, count, offset, stride) &
        result(status) bind(C, name="strata_node_set_path_external_float64_ptr_detailed")
      import :: c_ptr, c_char, c_int, c_size_t
      type(c_ptr), value :: node, data
      character(kind=c_char), dimension(*), intent(in) :: path
      integer(c_size_t), value :: count, offset, stride
      integer(c_int) :: status
    end function

    function c_strata_node_set_path_external_float32_ptr_detailed(node, path, data, count, offset, stride) &
        result(status) bind(C, name="strata_node_set_path_external_float32_ptr_detailed")
      import :: c_ptr, c_char, c_int, c_size_t
      type(c_ptr), value :: node, data
      character(kind=c_char), dimension(*), intent(in) :: path
      integer(c_size_t), value :: count, offset, stride
      integer(c_int) :: status
    end function

    function c_strata_node_set_path_external_int32_ptr_detailed(node, path, data, count, offset, stride) &
        result(status) bind(C, name="strata_node_set_path_external_int32_ptr_detailed")
      import :: c_ptr, c_char, c_int, c_size_t
      type(c_ptr), value :: node, data
      character(kind=c_char), dimension(*), intent(in) :: path
      integer(c_size_t), value :: count, offset, stride
      integer(c_int) :: status
    end function

    function c_strata_node_set_path_external_int64_ptr_detailed(node, path, data, count, offset, stride) &
        result(status) bind(C, name="strata_node_set_path_external_int64_ptr_detailed")
      import :: c_ptr, c_char, c_int, c_size_t
      type(c_ptr), value :: node, data
      character(kind=c_char), dimension(*), intent(in) :: path
      integer(c_size_t), value :: count, offset, stride
      integer(c_int) :: status
    end function

    function c_strata_node_has_path(node, path) result(found) bind(C, name="strata_node_has_path")
      import :: c_ptr, c_char, c_int
      type(c_ptr), value :: node
      character(kind=c_char), dimension(*), intent(in) :: path
      integer(c_int) :: found
    end function

    function c_strata_node_remove_path(node, path) result(status) bind(C, name="strata_node_remove_path")
      import :: c_ptr, c_char, c_int
      type(c_ptr), value :: node
      character(kind=c_char), dimension(*), intent(in) :: path
      integer(c_int) :: status
    end function

    function c_strata_node_fetch_path_as_int64(node, path, value) result(status) &
        bind(C, name="strata_node_fetch_path_as_int64")
      import :: c_ptr, c_char, c_int, c_int64_t
      type(c_ptr), value :: node
      character(kind=c_char), dimension(*), intent(in) :: path
      integer(c_int64_t), intent(out) :: value
      integer(c_int) :: status
    end function

    function c_strata_node_fetch_path_as_float64(node, path, value) result(status) &
        bind(C, name="strata_node_fetch_path_as_float64")
      import :: c_ptr, c_char, c_int, c_double
      type(c_ptr), value :: node
      character(kind=c_char), dimension(*), intent(in) :: path
      real(c_double), intent(out) :: value
      integer(c_int) :: status
    end function

    function c_strata_node_fetch_path_as_char8_str(node, path) result(text) &
        bind(C, name="strata_node_fetch_path_as_char8_str")
      import :: c_ptr, c_char
      type(c_ptr), value :: node
      character(kind=c_char), dimension(*), intent(in) :: path
      type(c_ptr) :: text
    end function

    function c_strata_node_to_json(node, indent) result(text) bind(C, name="strata_node_to_json")
      import :: c_ptr, c_int
      type(c_ptr), value :: node
      integer(c_int), value :: indent
      type(c_ptr) :: text
    end function

    ! Prints the tree as indented JSON to (C's) stdout. The same as the C function.
    function strata_node_print(node) result(status) bind(C, name="strata_node_print")
      import :: c_ptr, c_int
      type(c_ptr), value :: node
      integer(c_int) :: status
    end function

    ! Appends an empty child to the node (a list entry); its handle, c_null_ptr on failure.
    function strata_node_append(node) result(child) bind(C, name="strata_node_append")
      import :: c_ptr
      type(c_ptr), value :: node
      type(c_ptr) :: child
    end function

    ! The number of children of the node (0 for a leaf or an empty node).
    function strata_node_number_of_children(node) result(count) bind(C, name="strata_node_number_of_children")
      import :: c_ptr, c_size_t
      type(c_ptr), value :: node
      integer(c_size_t) :: count
    end function

    ! The child at index (0-based) of an object or a list; c_null_ptr past the last.
    function strata_node_child(node, index) result(child) bind(C, name="strata_node_child")
      import :: c_ptr, c_size_t
      type(c_ptr), value :: node
      integer(c_size_t), value :: index
      type(c_ptr) :: child
    end function

    function c_strata_blueprint_verify(mesh, topology) result(status) bind(C, name="strata_blueprint_verify")
      import :: c_ptr, c_int
      type(c_ptr), value :: mesh, topology
      integer(c_int) :: status
    end function

    function c_strata_blueprint_verify_info(mesh, topology, info) result(status) &
        bind(C, name="strata_blueprint_verify_info")
      import :: c_ptr, c_int
      type(c_ptr), value :: mesh, topology, info
      integer(c_int) :: status
    end function

    ! Opens a session on options; session is c_null_ptr after a failure. Collective.
    function strata_open(session, options) result(status) bind(C, name="strata_open")
      import :: c_ptr, c_int
      type(c_ptr), intent(out) :: session
      type(c_ptr), value :: options
      integer(c_int) :: status
    end function

    ! Publishes this rank's part of the mesh (read in place until the next publish). Collective.
    function strata_publish(session, mesh) result(status) bind(C, name="strata_publish")
      import :: c_ptr, c_int
      type(c_ptr), value :: session, mesh
      integer(c_int) :: status
    end function

    ! Runs actions on the published mesh (c_null_ptr: the actions given at open). Collective.
    function strata_execute(session, actions) result(status) bind(C, name="strata_execute")
      import :: c_ptr, c_int
      type(c_ptr), value :: session, actions
      integer(c_int) :: status
    end function

    ! Closes the session and frees it. Collective.
    function strata_close(session) result(status) bind(C, name="strata_close")
      import :: c_ptr, c_int
      type(c_ptr), value :: session
      integer(c_int) :: status
    end function

    ! Steering (docs/insitu.md): the C names' functions, with Fortran strings wrapped below.
    function c_strata_post_command(session, command) result(status) bind(C, name="strata_post_command")
      import :: c_ptr, c_char, c_int
      type(c_ptr), value :: session
      character(kind=c_char), dimension(*), intent(in) :: command
      integer(c_int) :: status
    end function

    ! Collective: waits up to timeout_s for a command posted on rank 0, then reads them all.
    function strata_poll(session, timeout_s) result(status) bind(C, name="strata_poll")
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: session
      real(c_double), value :: timeout_s
      integer(c_int) :: status
    end function

    ! The run's state into a node: paused, stop (0 or 1) and commands (a list of strings).
    function strata_run_state(session, state) result(status) bind(C, name="strata_run_state")
      import :: c_ptr, c_int
      type(c_ptr), value :: session, state
      integer(c_int) :: status
    end function

    ! The descendant at path, created when missing; c_null_ptr on failure. (In the submodule
    ! strata_tree, strata_tree.f90: its own object file, so that a program that does not call
    ! it does not need the C function, which a library before strata_node_fetch lacks.)
    module function strata_node_fetch(node, path) result(child)
      type(c_ptr), intent(in) :: node
      character(*), intent(in) :: path
      type(c_ptr) :: child
    end function

    function c_strlen(text) result(length) bind(C, name="strlen")
      import :: c_ptr, c_size_t
      type(c_ptr), value :: text
      integer(c_size_t) :: length
    end function

    subroutine c_free(memory) bind(C, name="free")
      import :: c_ptr
      type(c_ptr), value :: memory
    end subroutine
  end interface

contains

  ! ---- Helpers ---------------------------------------------------------------------------

  ! A Fortran string as a C string: trailing blanks dropped, NUL appended.
  pure function c_string(text) result(c_text)
    character(*), intent(in) :: text
    character(kind=c_char, len=:), allocatable :: c_text
    c_text = trim(text) // c_null_char
  end function

  ! A copy of the C string at text ("" for a NULL pointer).
  function f_string(text) result(f_text)
    type(c_ptr), intent(in) :: text
    character(len=:), allocatable :: f_text
    character(kind=c_char), pointer :: chars(:)
    integer :: i, length
    if (.not. c_associated(text)) then
      f_text = ""
      return
    end if
    length = int(c_strlen(text))
    call c_f_pointer(text, chars, [length])
    allocate(character(len=length) :: f_text)
    do i = 1, length
      f_text(i:i) = chars(i)
    end do
  end function

  ! The byte distance from one element of an array to the next (0 for fewer than two).
  function byte_stride(first, second, count) result(stride)
    type(c_ptr), intent(in) :: first, second
    integer, intent(in) :: count
    integer(c_intptr_t) :: stride
    stride = 0
    if (count >= 2) stride = transfer(second, stride) - transfer(first, stride)
  end function

  ! ---- Errors ----------------------------------------------------------------------------

  ! This thread's last error ("" after a success).
  function strata_last_error() result(message)
    character(len=:), allocatable :: message
    message = f_string(c_strata_last_error())
  end function

  ! The name of a status code ("STRATA_ERROR_INPUT").
  function strata_status_string(status) result(name)
    integer, intent(in) :: status
    character(len=:), allocatable :: name
    name = f_string(c_strata_status_string(int(status, c_int)))
  end function

  ! ---- Steering --------------------------------------------------------------------------

  ! Queues "pause", "resume", "step" or "stop" for the next step boundary (not collective).
  integer function strata_post_command(session, command)
    type(c_ptr), intent(in) :: session
    character(*), intent(in) :: command
    strata_post_command = c_strata_post_command(session, c_string(command))
  end function

  ! ---- Nodes -----------------------------------------------------------------------------

  integer function strata_node_parse_json(node, json_text)
    type(c_ptr), intent(in) :: node
    character(*), intent(in) :: json_text
    strata_node_parse_json = c_strata_node_parse_json(node, c_string(json_text))
  end function

  integer function strata_node_set_path_char8_str(node, path, value)
    type(c_ptr), intent(in) :: node
    character(*), intent(in) :: path, value
    strata_node_set_path_char8_str = c_strata_node_set_path_char8_str(node, c_string(path), c_string(value))
  end function

  integer function strata_node_set_path_int32(node, path, value)
    type(c_ptr), intent(in) :: node
    character(*), intent(in) :: path
    integer(c_int32_t), intent(in) :: value
    strata_node_set_path_int32 = c_strata_node_set_path_int32(node, c_string(path), value)
  end function

  integer function strata_node_set_path_int64(node, path, value)
    type(c_ptr), intent(in) :: node
    character(*), intent(in) :: path
    integer(c_int64_t), intent(in) :: value
    strata_node_set_path_int64 = c_strata_node_set_path_int64(node, c_string(path), value)
  end function

  integer function strata_node_set_path_float64(node, path, value)
    type(c_ptr), intent(in) :: node
    character(*), intent(in) :: path
    real(c_double), intent(in) :: value
    strata_node_set_path_float64 = c_strata_node_set_path_float64(node, c_string(path), value)
  end function

  ! Zero copy over a whole array or a section: count = size(data), the stride that of the
  ! section. The _detailed forms take count, offset and stride in bytes from data(1), as in C.

  integer function strata_node_set_path_external_float64_ptr(node, path, data)
    type(c_ptr), intent(in) :: node
    character(*), intent(in) :: path
    real(c_double), dimension(:), target, intent(in) :: data
    integer(c_intptr_t) :: stride
    if (size(data) == 0) then
      strata_node_set_path_external_float64_ptr = c_strata_node_set_path_external_float64_ptr_detailed( &
          node, c_string(path), c_null_ptr, 0_c_size_t, 0_c_size_t, 0_c_size_t)
      return
    end if
    stride = byte_stride(c_loc(data(1)), c_loc(data(min(2, size(data)))), size(data))
    if (stride < 0) then
      strata_node_set_path_external_float64_ptr = STRATA_ERROR_INVALID_ARGUMENT
      return
    end if
    strata_node_set_path_external_float64_ptr = c_strata_node_set_path_external_float64_ptr_detailed( &
        node, c_string(path), c_loc(data(1)), int(size(data), c_size_t), 0_c_size_t, int(stride, c_size_t))
  end function

  integer function strata_node_set_path_external_float64_ptr_detailed(node, path, data, count, offset, stride)
    type(c_ptr), intent(in) :: node
    character(*), intent(in) :: path
    real(c_double), dimension(*), target, intent(in) :: data
    integer(c_size_t), intent(in) :: count, offset, stride
    strata_node_set_path_external_float64_ptr_detailed = c_strata_node_set_path_external_float64_ptr_detailed( &
        node, c_string(path), c_loc(data(1)), count, offset, stride)
  end function

  integer function strata_node_set_path_external_float32_ptr(node, path, data)
    type(c_ptr), intent(in) :: node
    character(*), intent(in) :: path
    real(c_float), dimension(:), target, intent(in) :: data
    integer(c_intptr_t) :: stride
    if (size(data) == 0) then
      strata_node_set_path_external_float32_ptr = c_strata_node_set_path_external_float32_ptr_detailed( &
          node, c_string(path), c_null_ptr, 0_c_size_t, 0_c_size_t, 0_c_size_t)
      return
    end if
    stride = byte_stride(c_loc(data(1)), c_loc(data(min(2, size(data)))), size(data))
    if (stride < 0) then
      strata_node_set_path_external_float32_ptr = STRATA_ERROR_INVALID_ARGUMENT
      return
    end if
    strata_node_set_path_external_float32_ptr = c_strata_node_set_path_external_float32_ptr_detailed( &
        node, c_string(path), c_loc(data(1)), int(size(data), c_size_t), 0_c_size_t, int(stride, c_size_t))
  end function

  integer function strata_node_set_path_external_float32_ptr_detailed(node, path, data, count, offset, stride)
    type(c_ptr), intent(in) :: node
    character(*), intent(in) :: path
    real(c_float), dimension(*), target, intent(in) :: data
    integer(c_size_t), intent(in) :: count, offset, stride
    strata_node_set_path_external_float32_ptr_detailed = c_strata_node_set_path_external_float32_ptr_detailed( &
        node, c_string(path), c_loc(data(1)), count, offset, stride)
  end function

  integer function strata_node_set_path_external_int32_ptr(node, path, data)
    type(c_ptr), intent(in) :: node
    character(*), intent(in) :: path
    integer(c_int32_t), dimension(:), target, intent(in) :: data
    integer(c_intptr_t) :: stride
    if (size(data) == 0) then
      strata_node_set_path_external_int32_ptr = c_strata_node_set_path_external_int32_ptr_detailed( &
          node, c_string(path), c_null_ptr, 0_c_size_t, 0_c_size_t, 0_c_size_t)
      return
    end if
    stride = byte_stride(c_loc(data(1)), c_loc(data(min(2, size(data)))), size(data))
    if (stride < 0) then
      strata_node_set_path_external_int32_ptr = STRATA_ERROR_INVALID_ARGUMENT
      return
    end if
    strata_node_set_path_external_int32_ptr = c_strata_node_set_path_external_int32_ptr_detailed( &
        node, c_string(path), c_loc(data(1)), int(size(data), c_size_t), 0_c_size_t, int(stride, c_size_t))
  end function

  integer function strata_node_set_path_external_int32_ptr_detailed(node, path, data, count, offset, stride)
    type(c_ptr), intent(in) :: node
    character(*), intent(in) :: path
    integer(c_int32_t), dimension(*), target, intent(in) :: data
    integer(c_size_t), intent(in) :: count, offset, stride
    strata_node_set_path_external_int32_ptr_detailed = c_strata_node_set_path_external_int32_ptr_detailed( &
        node, c_string(path), c_loc(data(1)), count, offset, stride)
  end function

  integer function strata_node_set_path_external_int64_ptr(node, path, data)
    type(c_ptr), intent(in) :: node
    character(*), intent(in) :: path
    integer(c_int64_t), dimension(:), target, intent(in) :: data
    integer(c_intptr_t) :: stride
    if (size(data) == 0) then
      strata_node_set_path_external_int64_ptr = c_strata_node_set_path_external_int64_ptr_detailed( &
          node, c_string(path), c_null_ptr, 0_c_size_t, 0_c_size_t, 0_c_size_t)
      return
    end if
    stride = byte_stride(c_loc(data(1)), c_loc(data(min(2, size(data)))), size(data))
    if (stride < 0) then
      strata_node_set_path_external_int64_ptr = STRATA_ERROR_INVALID_ARGUMENT
      return
    end if
    strata_node_set_path_external_int64_ptr = c_strata_node_set_path_external_int64_ptr_detailed( &
        node, c_string(path), c_loc(data(1)), int(size(data), c_size_t), 0_c_size_t, int(stride, c_size_t))
  end function

  integer function strata_node_set_path_external_int64_ptr_detailed(node, path, data, count, offset, stride)
    type(c_ptr), intent(in) :: node
    character(*), intent(in) :: path
    integer(c_int64_t), dimension(*), target, intent(in) :: data
    integer(c_size_t), intent(in) :: count, offset, stride
    strata_node_set_path_external_int64_ptr_detailed = c_strata_node_set_path_external_int64_ptr_detailed( &
        node, c_string(path), c_loc(data(1)), count, offset, stride)
  end function

  ! 1 when the node has a descendant at path, else 0.
  integer function strata_node_has_path(node, path)
    type(c_ptr), intent(in) :: node
    character(*), intent(in) :: path
    strata_node_has_path = c_strata_node_has_path(node, c_string(path))
  end function

  integer function strata_node_remove_path(node, path)
    type(c_ptr), intent(in) :: node
    character(*), intent(in) :: path
    strata_node_remove_path = c_strata_node_remove_path(node, c_string(path))
  end function

  integer function strata_node_fetch_path_as_int64(node, path, value)
    type(c_ptr), intent(in) :: node
    character(*), intent(in) :: path
    integer(c_int64_t), intent(out) :: value
    strata_node_fetch_path_as_int64 = c_strata_node_fetch_path_as_int64(node, c_string(path), value)
  end function

  integer function strata_node_fetch_path_as_float64(node, path, value)
    type(c_ptr), intent(in) :: node
    character(*), intent(in) :: path
    real(c_double), intent(out) :: value
    strata_node_fetch_path_as_float64 = c_strata_node_fetch_path_as_float64(node, c_string(path), value)
  end function

  ! The string at path into value (a copy); STRATA_OK, or the status with the last error set.
  integer function strata_node_fetch_path_as_char8_str(node, path, value)
    type(c_ptr), intent(in) :: node
    character(*), intent(in) :: path
    character(len=:), allocatable, intent(out) :: value
    type(c_ptr) :: text
    text = c_strata_node_fetch_path_as_char8_str(node, c_string(path))
    value = f_string(text)
    strata_node_fetch_path_as_char8_str = STRATA_OK
    if (.not. c_associated(text)) strata_node_fetch_path_as_char8_str = failed_status()
  end function

  ! The tree as JSON into json (indent < 0: one line); STRATA_OK, or the status.
  integer function strata_node_to_json(node, indent, json)
    type(c_ptr), intent(in) :: node
    integer, intent(in) :: indent
    character(len=:), allocatable, intent(out) :: json
    type(c_ptr) :: text
    text = c_strata_node_to_json(node, int(indent, c_int))
    json = f_string(text)
    strata_node_to_json = STRATA_OK
    if (.not. c_associated(text)) then
      strata_node_to_json = failed_status()
    else
      call c_free(text)
    end if
  end function

  ! ---- Blueprint -------------------------------------------------------------------------

  ! STRATA_OK when the mesh converts; topology absent or "": the first.
  integer function strata_blueprint_verify(mesh, topology)
    type(c_ptr), intent(in) :: mesh
    character(*), intent(in), optional :: topology
    character(kind=c_char, len=:), allocatable, target :: name
    name = c_null_char
    if (present(topology)) name = c_string(topology)
    strata_blueprint_verify = c_strata_blueprint_verify(mesh, c_loc(name))
  end function

  ! Verifies into info: info/valid (1 or 0), info/message; topology "": the first.
  integer function strata_blueprint_verify_info(mesh, topology, info)
    type(c_ptr), intent(in) :: mesh, info
    character(*), intent(in) :: topology
    character(kind=c_char, len=:), allocatable, target :: name
    name = c_string(topology)
    strata_blueprint_verify_info = c_strata_blueprint_verify_info(mesh, c_loc(name), info)
  end function

  ! ---- Internal --------------------------------------------------------------------------

  ! The status of a C function that returned NULL: its message names the cause; the codes
  ! are told apart by what the message says only where the C API returns no status.
  integer function failed_status()
    failed_status = STRATA_ERROR_INPUT
    if (index(strata_last_error(), " is NULL") > 0) failed_status = STRATA_ERROR_INVALID_ARGUMENT
    if (index(strata_last_error(), "out of memory") > 0) failed_status = STRATA_ERROR_OUT_OF_MEMORY
  end function

end module strata
