# Fuzz targets (meson -Dfuzz=true with CC=clang): built with -fsanitize=fuzzer.
fuzz_scene = executable('fuzz_scene', 'fuzz_scene.c',
  c_args: ['-fsanitize=fuzzer'], link_args: ['-fsanitize=fuzzer'],
  dependencies: io_dep)

# The REPL: the ancf executable's own objects (so the list of app sources lives only in
# src/app/meson.build) linked with the harness. Its main() is shadowed by libFuzzer's, which the
# clang driver links (whole archive) ahead of the objects: -z muldefs keeps the first
# definition. --wrap=app_dispatch routes the REPL's dispatcher calls through the harness's
# guard (fuzz_repl.c).
fuzz_repl = executable('fuzz_repl', 'fuzz_repl.c',
  objects: ancf_exe.extract_all_objects(recursive: false),
  c_args: ['-fsanitize=fuzzer'],
  link_args: ['-fsanitize=fuzzer', '-Wl,-z,muldefs', '-Wl,--wrap=app_dispatch'],
  include_directories: src_inc,
  dependencies: [io_dep, solve_dep, reference_dep, render_dep, libedit_dep])
