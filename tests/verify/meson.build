scene_model_lib = static_library('scene_model', 'scene_model.c',
  c_args: ['-DSCENES_DIR="' + meson.project_source_root() / 'scenes' + '"'],
  include_directories: test_inc, dependencies: [io_dep])
verify_util = static_library('verify_util', 'solve_scene.c', 'path_scene.c', link_with: scene_model_lib,
  c_args: ['-DSCENES_DIR="' + meson.project_source_root() / 'scenes' + '"'],
  include_directories: test_inc, dependencies: [io_dep, solve_dep])
verify_dep = declare_dependency(link_with: verify_util, include_directories: test_inc,
  dependencies: [io_dep, solve_dep, reference_dep])
foreach t : ['table1', 'table2', 'resultants', 'arch', 'half_circle', 'path_analytic']
  test(t, executable('test_' + t, 'test_' + t + '.c', dependencies: verify_dep),
    suite: 'verify', timeout: 300)
endforeach

# dynamics (issue 5): Table 5, energy, order of accuracy, explicit stability; pendulum benchmark
dyn_util = static_library('dyn_util', 'dyn_util.c', link_with: scene_model_lib,
  c_args: ['-DSCENES_DIR="' + meson.project_source_root() / 'scenes' + '"'],
  include_directories: test_inc, dependencies: [io_dep, solve_dep])
dyn_dep = declare_dependency(link_with: dyn_util, include_directories: test_inc,
  dependencies: [io_dep, solve_dep])
test_table5 = executable('test_table5', 'test_table5.c', dependencies: dyn_dep)
test('table5_proposed', test_table5, args: ['proposed'], suite: 'verify', timeout: 1800)
test('table5_berzeri_shabana', test_table5, args: ['berzeri-shabana'], suite: 'verify', timeout: 1800)
foreach t : ['dynamics_energy', 'dynamics_order', 'dynamics_stability']
  test(t, executable('test_' + t, 'test_' + t + '.c', dependencies: dyn_dep),
    suite: 'verify', timeout: 1200)
endforeach
benchmark('pendulum-dynamics', executable('bench_pendulum', 'bench_pendulum.c', dependencies: dyn_dep),
  timeout: 900)

# eigen analysis (issue 4): Table 4 ring, Euler-Bernoulli beams, pre-stress, buckling; solver
# unit tests; ring benchmark dense vs sparse
eigen_util = static_library('eigen_util', 'eigen_util.c', link_with: scene_model_lib,
  c_args: ['-DSCENES_DIR="' + meson.project_source_root() / 'scenes' + '"'],
  include_directories: test_inc, dependencies: [io_dep, solve_dep])
eigen_dep = declare_dependency(link_with: eigen_util, include_directories: test_inc,
  dependencies: [io_dep, solve_dep, reference_dep])
foreach t : ['table4', 'beam_modes']
  test(t, executable('test_' + t, 'test_' + t + '.c', dependencies: eigen_dep),
    suite: 'verify', timeout: 300)
endforeach
test('eigen_solvers', executable('test_eigen_solvers', 'test_eigen_solvers.c',
    dependencies: [eigen_dep, testmat_dep]),
  suite: 'unit', timeout: 300)
benchmark('ring-eigen', executable('bench_eigen', 'bench_eigen.c', dependencies: eigen_dep),
  timeout: 900)

# parallel assembly (issue 9, Speed): 1 vs 2 threads per element count, break-even, full static
# solve, pattern build
benchmark('assembly-threads', executable('bench_assembly', 'bench_assembly.c',
    c_args: ['-DSCENES_DIR="' + meson.project_source_root() / 'scenes' + '"'],
    include_directories: test_inc, dependencies: [io_dep, solve_dep]),
  timeout: 900)

# speed against accuracy (issue 9): the convergence and work-precision studies of the CLI
python3 = find_program('python3')
test('studies', python3, args: [files('test_studies.py'), ancf_exe, meson.project_source_root() / 'scenes'],
  suite: 'verify', timeout: 600)

# stability maps (issue 9, item 3): largest single load increment (half circle), largest stable
# time step against 2/omega_max (pendulum); `ancf study stability --json`. It writes a chart:
# Mesa keeps allocations until exit (tests/snapshot/lsan.supp, for the sanitizer build).
test('stability', python3, args: [files('test_stability.py'), ancf_exe, meson.project_source_root() / 'scenes'],
  suite: 'verify', timeout: 300,
  env: ['LSAN_OPTIONS=suppressions=' + meson.project_source_root() / 'tests/snapshot/lsan.supp' + ':print_suppressions=0'])

# scenes sized to a tolerance (issue 9, item 4): the "accuracy" key on the cantilever tip (1e-6,
# 1e-8: chosen mesh below, next coarser above, against the elastica), the pendulum's dt
# (against a 256x finer step), an unreachable tolerance (exit status 1); its bad-input cases
# are in tests/bad-input (accuracy_*)
test('accuracy', python3, args: [files('test_accuracy.py'), ancf_exe, meson.project_source_root() / 'scenes'],
  suite: 'verify', timeout: 300)
