# fem: scene definition, element kernel, model, dof map, assembly, sampling.
fem_def_lib = static_library('ancf_fem_def', 'scene_def.c', include_directories: src_inc)
fem_def_dep = declare_dependency(link_with: fem_def_lib, include_directories: src_inc)

fem_lib = static_library('ancf_fem',
  'quadrature.c', 'shape.c', 'element.c', 'model.c', 'assembly.c', 'sampling.c',
  include_directories: src_inc,
  dependencies: [core_dep, fem_def_dep])
fem_dep = declare_dependency(link_with: fem_lib, include_directories: src_inc,
  dependencies: [core_dep, fem_def_dep])
