# Fuzz targets (meson -Dfuzz=true with CC=clang): built with -fsanitize=fuzzer.
fuzz_scene = executable('fuzz_scene', 'fuzz_scene.c',
  c_args: ['-fsanitize=fuzzer'], link_args: ['-fsanitize=fuzzer'],
  dependencies: io_dep)
