# reference: analytic and semi-analytic reference solutions (extensible elastica).
reference_lib = static_library('ancf_reference', ['elastica.c', 'ring.c', 'euler_bernoulli.c', 'circle_bending.c'],
  include_directories: src_inc,
  dependencies: [core_dep, m_dep])
reference_dep = declare_dependency(link_with: reference_lib, include_directories: src_inc,
  dependencies: [core_dep, m_dep])
