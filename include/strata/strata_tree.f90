! strata_tree.f90 — the part of the Fortran module `strata` (strata.f90) that navigates a
! tree by path: a submodule, compiled to an object of its own, so that a program links the C
! function strata_node_fetch only when it calls strata_node_fetch.
submodule (strata) strata_tree
  implicit none

  interface
    function c_strata_node_fetch(node, path) result(child) bind(C, name="strata_node_fetch")
      import :: c_ptr, c_char
      type(c_ptr), value :: node
      character(kind=c_char), dimension(*), intent(in) :: path
      type(c_ptr) :: child
    end function
  end interface

contains

  module function strata_node_fetch(node, path) result(child)
    type(c_ptr), intent(in) :: node
    character(*), intent(in) :: path
    type(c_ptr) :: child
    ! (The C string made here, not by the parent's c_string: gfortran keeps a module's
    ! private procedures local to the module's object, out of its submodules' reach.)
    child = c_strata_node_fetch(node, trim(path) // c_null_char)
  end function

end submodule strata_tree
