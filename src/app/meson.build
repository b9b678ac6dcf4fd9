# app: command table shared by CLI and REPL, output formatting, main.
# the embedded default scene, by render's build-time embed tool (text mode: NUL-terminated)
default_scene_c = custom_target('default_scene',
  input: files('../../scenes/cantilever-tip-load.json'),
  output: 'default_scene.c',
  command: [embed_bin, '@INPUT@', '@OUTPUT@', 'ancf_default_scene_json', 'text'])

# The REPL (repl.c, session.h): libedit's readline-compatible API for line editing (libedit-dev).
libedit_dep = dependency('libedit')
repl_src = files('repl.c', 'session.c', 'cmd_session.c', 'cmd_session_studies.c', 'progress.c')

ancf_exe = executable('ancf', repl_src,
  'main.c', 'commands.c', 'scene_args.c', 'describe.c', 'json_writer.c', 'json_sample.c', 'atomic_file.c',
  'cmd_run.c', 'study_static.c', 'study_path.c', 'study_dynamic.c', 'study_eigen.c', 'cmd_bench.c', 'cmd_reference.c',
  'scene_solve.c', 'quantity.c', 'conv_fit.c', 'accuracy.c', 'study_sweep.c', 'study_convergence.c', 'study_stability.c', 'study_stability_static.c',
  'study_stability_dynamic.c', 'study_stability_dyn_out.c', 'cmd_study.c', 'render_cli.c', 'cmd_render.c', 'cmd_plot.c', default_scene_c,
  c_args: ['-DANCF_VERSION="' + meson.project_version() + '"'],
  include_directories: src_inc,
  dependencies: [io_dep, solve_dep, reference_dep, render_dep, libedit_dep],
  install: true)

benchmark('cantilever-static', ancf_exe, args: ['bench', '--repeat', '3'], timeout: 900)
# Path following (issue 3): the 215 degree arch path with 256 elements, the half circle.
benchmark('arch-path-256', ancf_exe, args: ['run', 'scenes/arch-215.json', '--set', 'beam.elements=256'],
  workdir: meson.project_source_root(), timeout: 300)
benchmark('half-circle-256', ancf_exe, args: ['run', 'scenes/half-circle-torque.json', '--set', 'beam.elements=256'],
  workdir: meson.project_source_root(), timeout: 300)
# Speed against accuracy (issue 9): work-precision of the cantilever per formulation, of the
# pendulum (16 elements, t = 1.21 s) per integrator.
benchmark('work-precision-cantilever', ancf_exe, args: ['study', 'work-precision', 'scenes/cantilever-tip-load.json',
    '--formulations', 'proposed,berzeri-shabana,st-venant-kirchhoff', '--elements', '1,2,4,8,16,32,64,128,256,512'],
  workdir: meson.project_source_root(), timeout: 900)
benchmark('work-precision-pendulum', ancf_exe, args: ['study', 'work-precision', 'scenes/flexible-pendulum.json',
    '--set', 'beam.elements=16', '--time', '1.21', '--integrators', 'trapezoidal,generalized-alpha,explicit',
    '--dt', '1e-3,5e-4,2.5e-4,1.25e-4,6.25e-5,3.125e-5,1.5625e-5', '--targets', '1e-3,1e-5', '--repeat', '1'],
  workdir: meson.project_source_root(), timeout: 900)
