threads_dep = dependency('threads')
core_lib = static_library('ancf_core',
  'status.c', 'log.c', 'alloc.c', 'timer.c', 'thread_pool.c',
  include_directories: src_inc, dependencies: threads_dep)
core_dep = declare_dependency(link_with: core_lib, include_directories: src_inc,
  dependencies: [m_dep, threads_dep])
