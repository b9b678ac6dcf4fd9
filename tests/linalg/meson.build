# linalg tests: CSC type, every backend on beam-shaped matrices, inertia, singular input,
# allocation-free refactorisation; plus the linsolve benchmark (meson test --benchmark).
testmat_lib = static_library('linalg_testmat', 'testmat.c',
  include_directories: test_inc, dependencies: linalg_dep)
testmat_dep = declare_dependency(link_with: testmat_lib, dependencies: linalg_dep)

foreach t : ['sparse', 'linsolve_solve', 'linsolve_inertia', 'linsolve_singular',
             'linsolve_noalloc']
  test(t, executable('test_' + t, 'test_' + t + '.c',
      include_directories: test_inc, dependencies: testmat_dep),
    suite: 'unit', timeout: 300)
endforeach

benchmark('linsolve', executable('bench_linsolve', 'bench_linsolve.c',
    include_directories: test_inc, dependencies: testmat_dep),
  timeout: 600)
