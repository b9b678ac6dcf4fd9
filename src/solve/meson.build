# solve: Newton, statics (dynamics, modal and path following come with their issues).
solve_lib = static_library('ancf_solve', 'newton.c', 'statics.c', 'static_stepper.c', 'path.c', 'dynamics.c',
  'modal.c', 'modal_buckling.c',
  include_directories: src_inc, dependencies: [fem_dep, linalg_dep])
solve_dep = declare_dependency(link_with: solve_lib, include_directories: src_inc,
  dependencies: [fem_dep, linalg_dep])
