project('ancf', 'c',
  version: '0.1.0',
  license: 'GPL-2.0-or-later',
  meson_version: '>=0.63',
  default_options: ['c_std=c11', 'warning_level=3', 'buildtype=release', 'b_ndebug=if-release'])

cc = meson.get_compiler('c')
# Repeatable floating point: no fused multiply-add contraction (DESIGN.md, Numerics).
add_project_arguments('-ffp-contract=off', '-D_POSIX_C_SOURCE=200809L', language: 'c')
add_project_arguments(cc.get_supported_arguments(['-Wshadow', '-Wstrict-prototypes',
  '-Wmissing-prototypes', '-Wno-unused-parameter']), language: 'c')

if get_option('fuzz')
  # coverage instrumentation for libFuzzer in every library the targets link, except the
  # numerics (tests/fuzz/coverage_ignore.txt)
  add_project_arguments('-fsanitize=fuzzer-no-link', '-fsanitize-coverage-ignorelist=' +
    meson.project_source_root() / 'tests/fuzz/coverage_ignore.txt', language: 'c')
endif

m_dep = cc.find_library('m')
src_inc = include_directories('src')

subdir('src/core')
subdir('src/linalg')
subdir('src/fem')
subdir('src/reference')
subdir('src/solve')
subdir('src/io')
subdir('src/render')
subdir('src/app')
if get_option('tests')
  subdir('tests')
endif
if get_option('fuzz')
  subdir('tests/fuzz')
endif
