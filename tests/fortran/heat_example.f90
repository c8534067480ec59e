! A Fortran solver instrumented with strata, as a user would write it: under mpiexec each
! rank owns a slab of the unit box (split along x) as a uniform grid with a vertex field,
! opens a session on MPI_COMM_WORLD writing into the directory given as the first argument,
! and for up to 10 steps updates the field, publishes it (read in place) and executes one
! scene: a pseudocolor plot of the field rendered at 64 x 64 to step_<cycle>.png. At step 3
! the last rank posts a "stop" steering command (as a viewer would); every rank reads it at
! that step's end and the loop ends after 3 steps. Every status is checked: a failure prints
! strata_last_error() and stops with 1.
!   mpiexec -n 2 heat_example OUTPUT_DIR
program heat_example
  use, intrinsic :: iso_c_binding
  use mpi
  use strata
  implicit none

  integer, parameter :: n = 9  ! points per side of each rank's slab
  real(c_double), target :: temperature(n * n * n)
  type(c_ptr) :: session, options, mesh, actions, action, scene, state
  integer(c_int64_t) :: stop
  character(len=1024) :: output_dir
  integer :: rank, ranks, ierr, step, i, j, k
  real(c_double) :: x0, dx, x, y, z

  call MPI_Init(ierr)
  call MPI_Comm_rank(MPI_COMM_WORLD, rank, ierr)
  call MPI_Comm_size(MPI_COMM_WORLD, ranks, ierr)
  if (command_argument_count() /= 1) call fail("usage: heat_example OUTPUT_DIR")
  call get_command_argument(1, output_dir)

  ! This rank's slab: x in [rank, rank + 1] / ranks, the whole of y and z.
  dx = 1d0 / (ranks * (n - 1))
  x0 = real(rank, c_double) / ranks

  options = strata_node_create()
  call check(strata_node_set_path_int32(options, "mpi_comm", MPI_COMM_WORLD), "set mpi_comm")
  call check(strata_node_set_path_char8_str(options, "default_dir", output_dir), "set default_dir")
  call check(strata_open(session, options), "strata_open")

  mesh = strata_node_create()
  call check(strata_node_set_path_char8_str(mesh, "coordsets/coords/type", "uniform"), "set coordset type")
  call check(strata_node_set_path_int32(mesh, "coordsets/coords/dims/i", n), "set dims/i")
  call check(strata_node_set_path_int32(mesh, "coordsets/coords/dims/j", n), "set dims/j")
  call check(strata_node_set_path_int32(mesh, "coordsets/coords/dims/k", n), "set dims/k")
  call check(strata_node_set_path_float64(mesh, "coordsets/coords/origin/x", x0), "set origin/x")
  call check(strata_node_set_path_float64(mesh, "coordsets/coords/origin/y", 0d0), "set origin/y")
  call check(strata_node_set_path_float64(mesh, "coordsets/coords/origin/z", 0d0), "set origin/z")
  call check(strata_node_set_path_float64(mesh, "coordsets/coords/spacing/dx", dx), "set spacing/dx")
  call check(strata_node_set_path_float64(mesh, "coordsets/coords/spacing/dy", 1d0 / (n - 1)), "set spacing/dy")
  call check(strata_node_set_path_float64(mesh, "coordsets/coords/spacing/dz", 1d0 / (n - 1)), "set spacing/dz")
  call check(strata_node_set_path_char8_str(mesh, "topologies/mesh/type", "uniform"), "set topology type")
  call check(strata_node_set_path_char8_str(mesh, "topologies/mesh/coordset", "coords"), "set topology coordset")
  call check(strata_node_set_path_char8_str(mesh, "fields/temperature/association", "vertex"), "set association")
  call check(strata_node_set_path_char8_str(mesh, "fields/temperature/topology", "mesh"), "set field topology")
  call check(strata_node_set_path_external_float64_ptr(mesh, "fields/temperature/values", temperature), &
             "set temperature")

  ! The actions, Ascent's way: a list with one add_scenes action.
  actions = strata_node_create()
  action = strata_node_append(actions)
  if (.not. c_associated(action)) call fail("strata_node_append")
  call check(strata_node_set_path_char8_str(action, "action", "add_scenes"), "set action")
  scene = strata_node_fetch(action, "scenes/s1")
  if (.not. c_associated(scene)) call fail("strata_node_fetch scenes/s1")
  call check(strata_node_set_path_char8_str(scene, "plots/p1/type", "pseudocolor"), "set plot type")
  call check(strata_node_set_path_char8_str(scene, "plots/p1/field", "temperature"), "set plot field")
  call check(strata_node_set_path_char8_str(scene, "renders/r1/image_prefix", "step_%04d"), "set image_prefix")
  call check(strata_node_set_path_int32(scene, "renders/r1/image_width", 64), "set image_width")
  call check(strata_node_set_path_int32(scene, "renders/r1/image_height", 64), "set image_height")
  if (strata_node_number_of_children(actions) /= 1) call fail("actions has not 1 child")

  state = strata_node_create()
  do step = 1, 10
    ! A hot spot that moves along x, step by step.
    do k = 0, n - 1
      do j = 0, n - 1
        do i = 0, n - 1
          x = x0 + i * dx
          y = j / real(n - 1, c_double)
          z = k / real(n - 1, c_double)
          temperature(1 + i + n * (j + n * k)) = exp(-8d0 * ((x - 0.25d0 * step)**2 + (y - 0.5d0)**2 + (z - 0.5d0)**2))
        end do
      end do
    end do
    call check(strata_node_set_path_int32(mesh, "state/cycle", step), "set state/cycle")
    call check(strata_node_set_path_float64(mesh, "state/time", 0.1d0 * step), "set state/time")
    call check(strata_publish(session, mesh), "strata_publish")
    if (step == 3 .and. rank == ranks - 1) call check(strata_post_command(session, "stop"), "strata_post_command")
    call check(strata_execute(session, actions), "strata_execute")
    call check(strata_run_state(session, state), "strata_run_state")
    call check(strata_node_fetch_path_as_int64(state, "stop", stop), "fetch stop")
    if (stop == 1) exit
  end do
  if (step /= 3) call fail("the stop command did not end the run at step 3")

  call check(strata_close(session), "strata_close")
  call strata_node_destroy(state)
  call strata_node_destroy(actions)
  call strata_node_destroy(mesh)
  call strata_node_destroy(options)
  if (rank == 0) print '(a)', "heat_example: 3 steps rendered, then stopped by a steering command"
  call MPI_Finalize(ierr)

contains

  subroutine check(status, what)
    integer, intent(in) :: status
    character(*), intent(in) :: what
    if (status /= STRATA_OK) call fail(what // ": " // strata_status_string(status))
  end subroutine

  subroutine fail(what)
    character(*), intent(in) :: what
    integer :: abort_ierr
    print '(a, i0, a)', "heat_example (rank ", rank, "): " // what
    print '(a)', "  strata_last_error(): " // strata_last_error()
    call MPI_Abort(MPI_COMM_WORLD, 1, abort_ierr)
    stop 1
  end subroutine

end program heat_example
