# io: scene JSON -> ancf_scene_def (the only files that include cJSON)
cjson_dep = dependency('libcjson')

io_lib = static_library('ancf_io', [
    'io_text.c',
    'json_alloc.c',
    'did_you_mean.c',
    'json_path.c',
    'json_lines.c',
    'scene_check.c',
    'scene_parse.c',
    'scene_beam.c',
    'scene_geometry.c',
    'scene_section.c',
    'scene_at.c',
    'scene_supports.c',
    'scene_loads.c',
    'scene_study.c',
    'scene_study_dynamic.c',
    'scene_study_eigen.c',
    'scene_study_path.c',
    'scene_accuracy.c',
    'scene_overrides.c',
    'scene_io.c',
    'scene_save.c',
  ],
  include_directories: src_inc,
  dependencies: [core_dep, fem_def_dep, cjson_dep])

io_dep = declare_dependency(link_with: io_lib, include_directories: src_inc,
  dependencies: [core_dep, fem_def_dep])
