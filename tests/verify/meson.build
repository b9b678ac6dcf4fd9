verify_util = static_library('verify_util', 'solve_scene.c',
  c_args: ['-DSCENES_DIR="' + meson.project_source_root() / 'scenes' + '"'],
  include_directories: test_inc, dependencies: [io_dep, solve_dep])
verify_dep = declare_dependency(link_with: verify_util, include_directories: test_inc,
  dependencies: [io_dep, solve_dep, reference_dep])
foreach t : ['table1', 'table2', 'resultants']
  test(t, executable('test_' + t, 'test_' + t + '.c', dependencies: verify_dep),
    suite: 'verify', timeout: 300)
endforeach
