# app: command table shared by CLI and REPL, output formatting, main.
embed_file = executable('embed_file', 'embed_file.c', native: true)
default_scene_c = custom_target('default_scene',
  input: files('../../scenes/cantilever-tip-load.json'),
  output: 'default_scene.c',
  command: [embed_file, '@INPUT@', '@OUTPUT@', 'ancf_default_scene_json'])

ancf_exe = executable('ancf',
  'main.c', 'commands.c', 'scene_args.c', 'describe.c', 'json_writer.c',
  'cmd_run.c', 'study_static.c', 'cmd_bench.c', 'cmd_reference.c', default_scene_c,
  c_args: ['-DANCF_VERSION="' + meson.project_version() + '"'],
  include_directories: src_inc,
  dependencies: [io_dep, solve_dep, reference_dep],
  install: true)

benchmark('cantilever-static', ancf_exe, args: ['bench', '--repeat', '3'], timeout: 900)
