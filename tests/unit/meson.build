test('element', executable('test_element', 'test_element.c',
  include_directories: test_inc, dependencies: fem_dep), suite: 'unit')
test('statics', executable('test_statics', 'test_statics.c',
  include_directories: test_inc, dependencies: solve_dep), suite: 'unit')
