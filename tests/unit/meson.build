test('element', executable('test_element', 'test_element.c',
  include_directories: test_inc, dependencies: fem_dep), suite: 'unit')
test('statics', executable('test_statics', 'test_statics.c',
  include_directories: test_inc, dependencies: solve_dep), suite: 'unit')
test('path', executable('test_path', 'test_path.c',
  include_directories: test_inc, dependencies: solve_dep), suite: 'unit')
test('dynamics', executable('test_dynamics', 'test_dynamics.c',
  include_directories: test_inc, dependencies: solve_dep), suite: 'unit', timeout: 300)
test('assembly_threads', executable('test_assembly_threads', 'test_assembly_threads.c',
  include_directories: test_inc, dependencies: solve_dep), suite: 'unit', timeout: 300)
# every allocation of a load + build + solve run failed in turn (issue 8)
test('alloc_fail', executable('test_alloc_fail', 'test_alloc_fail.c',
  c_args: ['-DSCENES_DIR="' + meson.project_source_root() / 'scenes' + '"'],
  include_directories: test_inc, dependencies: [io_dep, solve_dep]), suite: 'unit', timeout: 300)
