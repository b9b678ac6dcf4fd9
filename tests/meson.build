test_inc = include_directories('.')

# valgrind memcheck (issue 8): `meson test -C build --setup valgrind TEST...`; build.sh runs the
# compiled unit and verify programs under it, less those README (Tests) names. Any memcheck error
# or leak fails the test; ANCF_QUICK=1 lets slow tests use a smaller size with the same
# assertions. Suppressions (valgrind.supp) only for third-party code.
valgrind = find_program('valgrind', required: false)
if valgrind.found()
  add_test_setup('valgrind',
    exe_wrapper: [valgrind, '--error-exitcode=1', '--leak-check=full',
                  '--errors-for-leak-kinds=definite,indirect,possible',
                  '--show-leak-kinds=definite,indirect,possible',
                  '--suppressions=' + meson.current_source_dir() / 'valgrind.supp',
                  '--num-callers=30'],
    env: ['ANCF_QUICK=1'],
    timeout_multiplier: 20)
endif

subdir('unit')
subdir('linalg')
subdir('reference')
subdir('verify')
subdir('bad-input')
subdir('repl')
subdir('snapshot')
