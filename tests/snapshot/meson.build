# snapshot suite: shipped scenes rendered by `ancf render` / `ancf plot` and compared with the
# goldens in snapshots/ by decoded pixels (per-channel tolerance 8/255, at most 0.2 % of the
# pixels beyond it); on failure the actual image and a diff image are left in
# BUILD/tests/snapshot/actual/. Regenerate the goldens (then look at every one) with
#   ANCF_UPDATE_SNAPSHOTS=1 meson test -C build --suite snapshot
# Also: OSMesa and EGL give identical pixels (suite snapshot), the colour bar spans the
# field's range (snapshot), PNG writing and the pure helpers (unit), bad input to render and
# plot (bad-input), and the render benchmark (meson test --benchmark).
# Mesa's llvmpipe keeps some allocations until exit: lsan.supp silences those (only Mesa's
# own libraries; see the file) for sanitizer builds.
lsan_env = ['LSAN_OPTIONS=suppressions=' + meson.current_source_dir() / 'lsan.supp' + ':print_suppressions=0']

test('png_io', executable('test_png', 'test_png.c', include_directories: test_inc, dependencies: render_dep),
  suite: 'unit', env: lsan_env)
test('render_util', executable('test_render_util', 'test_render_util.c', include_directories: test_inc,
  dependencies: render_dep), suite: 'unit', env: lsan_env)

cantilever = 'scenes/cantilever-tip-load.json'
ring = 'tests/snapshot/scenes/ring-pull.json'
arch = 'scenes/arch-215.json'
pendulum = 'scenes/flexible-pendulum.json'
ring_eigen = 'scenes/ring-eigen.json'
# The shipped pendulum has 128 elements and dt = 5e-5 s; the snapshots use 32 elements and
# dt = 5e-4 s (well under a second), whose tip at t = 0.528 s lies within 0.4 mm of the
# 128-element run's (0.13586, -1.37388) m: the same picture (Fig. 17). The energy plot is a
# short run (t <= 1 s) of 16 elements with dt = 1e-3 s.
pendulum_coarse = ['--set', 'beam.elements=32', '--set', 'study.dt=5e-4']
pendulum_short = ['--set', 'beam.elements=16', '--set', 'study.dt=1e-3', '--set', 'study.t_end=1',
  '--set', 'study.output_every=0.005']
test('colorbar_limits', executable('test_colorbar', 'test_colorbar.c', include_directories: test_inc,
  dependencies: [render_dep, io_dep, solve_dep]),
  args: [cantilever, ring], workdir: meson.project_source_root(), suite: 'snapshot', env: lsan_env)

bench_render = executable('bench_render', 'bench_render.c', include_directories: test_inc,
  dependencies: [render_dep, io_dep, solve_dep])
benchmark('render', bench_render, args: [cantilever, meson.current_build_dir()],
  workdir: meson.project_source_root(), timeout: 600)

snapshot_tool = executable('snapshot_tool', 'snapshot_tool.c', include_directories: test_inc,
  dependencies: render_dep)
sh = find_program('sh')
golden_dir = meson.project_source_root() / 'snapshots'
actual_dir = meson.current_build_dir() / 'actual'
# [golden name, ancf arguments (without --out)]
snapshots = [
  ['cantilever-N-proposed', ['render', cantilever, '--field', 'N']],
  ['cantilever-M-proposed', ['render', cantilever, '--field', 'M']],
  ['cantilever-N-berzeri-shabana', ['render', cantilever, '--field', 'N', '--set', 'beam.formulation=berzeri-shabana']],
  ['cantilever-M-berzeri-shabana', ['render', cantilever, '--field', 'M', '--set', 'beam.formulation=berzeri-shabana']],
  ['ring-M', ['render', ring, '--field', 'M']],
  ['cantilever-load-steps', ['render', cantilever, '--overlay', '4', '--field', 'none']],
  ['plot-N', ['plot', cantilever, 'N']],
  ['plot-M', ['plot', cantilever, 'M']],
  ['plot-convergence', ['plot', cantilever, 'convergence']],
  ['plot-load-displacement', ['plot', cantilever, 'load-displacement']],
  # Fig. 15: the reference and the three equilibria at F = 400 N (study.report_loads)
  ['arch-400N-equilibria', ['render', arch, '--field', 'M']],
  ['pendulum-t0.528', ['render', pendulum, '--time', '0.528', '--field', 'M'] + pendulum_coarse],
  ['plot-energy', ['plot', pendulum, 'energy'] + pendulum_short],
  ['ring-mode1', ['render', ring_eigen, '--mode', '1', '--field', 'M']],
  # Figs. 9-10: the half circle's tip error, proposed (order 4) and Berzeri-Shabana (levels off)
  ['study-convergence-half-circle', ['study', 'convergence', 'scenes/half-circle-torque.json', '--formulations',
    'proposed,berzeri-shabana', '--elements', '3,6,12,24,48,96,192,384']],
]
if is_variable('ancf_exe')
  foreach s : snapshots
    test(s[0], sh,
      args: [files('run_snapshot.sh'), snapshot_tool, ancf_exe, golden_dir, actual_dir, s[0]] + s[1],
      workdir: meson.project_source_root(), suite: 'snapshot', env: lsan_env, timeout: 120)
    test('backends-' + s[0], sh,
      args: [files('run_backends.sh'), snapshot_tool, ancf_exe, actual_dir, s[0]] + s[1],
      workdir: meson.project_source_root(), suite: 'snapshot', env: lsan_env, timeout: 120)
  endforeach
  test('ring-mode-frames', sh,
    args: [files('run_mode_frames.sh'), snapshot_tool, ancf_exe, actual_dir / 'ring-mode-frames', ring_eigen],
    workdir: meson.project_source_root(), suite: 'snapshot', env: lsan_env, timeout: 120)

  # [name, expected text on stderr, arguments; OUT is replaced by an empty directory that
  # must stay empty]
  bad = [
    ['render-unknown-field', 'unknown field \'Q\'', ['render', cantilever, '--field', 'Q', '--out', 'OUT']],
    ['render-field-case', 'did you mean \'N\'', ['render', cantilever, '--field', 'n', '--out', 'OUT']],
    ['render-zero-size', 'each side must be 64 to 8192 pixels', ['render', cantilever, '--size', '0x0', '--out', 'OUT']],
    ['render-huge-size', 'each side must be 64 to 8192 pixels',
     ['render', cantilever, '--size', '100000x100000', '--out', 'OUT']],
    ['render-too-many-pixels', 'at most 33177600 pixels',
     ['render', cantilever, '--size', '8192x8192', '--out', 'OUT']],
    ['render-bad-size', 'expected WIDTHxHEIGHT', ['render', cantilever, '--size', '1280', '--out', 'OUT']],
    ['render-missing-dir', 'No such file or directory', ['render', cantilever, '--out', 'OUT/missing/']],
    ['render-missing-dir-file', 'No such file or directory', ['render', cantilever, '--out', 'OUT/missing/x.png']],
    ['render-not-a-dir', 'is not a directory', ['render', cantilever, '--out', '/dev/null/x.png']],
    ['render-no-out', '--out DIR or --out FILE.png is required', ['render', cantilever]],
    ['render-bad-backend', 'expected auto, osmesa or egl', ['render', cantilever, '--backend', 'vulkan', '--out', 'OUT']],
    ['render-bad-png-level', 'expected an integer from 0', ['render', cantilever, '--png-level', '12', '--out', 'OUT']],
    ['render-bad-scene', 'beam.elements', ['render', cantilever, '--set', 'beam.elements=0', '--out', 'OUT']],
    ['plot-unknown-kind', 'unknown plot kind \'energi\'', ['plot', cantilever, 'energi', '--out', 'OUT/x.png']],
    ['plot-out-not-png', 'give a name ending in .png', ['plot', cantilever, 'N', '--out', 'OUT']],
    ['plot-no-elastica', 'no elastica reference', ['plot', ring, 'convergence', '--out', 'OUT/x.png']],
    ['plot-energy-static', 'has no dynamic study', ['plot', cantilever, 'energy', '--out', 'OUT/x.png']],
    ['render-mode-too-high', 'elastic modes', ['render', ring_eigen, '--mode', '999', '--out', 'OUT']],
    ['render-mode-static', '--mode is for eigen studies', ['render', cantilever, '--mode', '2', '--out', 'OUT']],
    ['render-bad-time', 'expected a time >= 0', ['render', pendulum, '--time', '-1', '--out', 'OUT']],
  ]
  foreach b : bad
    test(b[0], sh, args: [files('run_bad.sh'), ancf_exe, b[1]] + b[2],
      workdir: meson.project_source_root(), suite: 'bad-input', env: lsan_env)
  endforeach
endif
