# linalg: sparse type and linear-solver backends (the only code that includes SuiteSparse/LAPACK)
suitesparse_inc = include_directories('/usr/include/suitesparse', is_system: true)
suitesparse_libs = []
foreach name : ['klu', 'cholmod', 'umfpack', 'amd', 'colamd', 'btf', 'suitesparseconfig']
  suitesparse_libs += cc.find_library(name)
endforeach
foreach h : ['klu.h', 'cholmod.h', 'umfpack.h', 'SuiteSparse_config.h']
  if not cc.has_header(h, include_directories: suitesparse_inc)
    error('SuiteSparse header ' + h + ' not found in /usr/include/suitesparse')
  endif
endforeach
suitesparse_dep = declare_dependency(include_directories: suitesparse_inc,
  dependencies: suitesparse_libs)
lapack_deps = [dependency('lapacke'), dependency('lapack'), dependency('blas')]

linalg_ext_deps = [suitesparse_dep] + lapack_deps
linalg_ext_deps += dependency('arpack') # eigen_arpack.c (libarpack2-dev)

linalg_lib = static_library('ancf_linalg',
  ['sparse.c', 'linsolve.c', 'linsolve_klu.c', 'linsolve_cholmod.c', 'linsolve_umfpack.c',
   'linsolve_dense.c',
   'eigen.c', 'eigen_dense.c', 'eigen_arpack.c'],
  include_directories: src_inc,
  dependencies: [core_dep] + linalg_ext_deps)

linalg_dep = declare_dependency(link_with: linalg_lib, include_directories: src_inc,
  dependencies: [core_dep] + linalg_ext_deps)
