core_lib = static_library('ancf_core',
  'status.c', 'log.c', 'alloc.c', 'timer.c',
  include_directories: src_inc)
core_dep = declare_dependency(link_with: core_lib, include_directories: src_inc, dependencies: m_dep)
