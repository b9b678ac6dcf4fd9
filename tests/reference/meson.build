# reference: extensible elastica reference solver (verify suite).
test('elastica-table1',
  executable('test_elastica_table1', 'test_elastica_table1.c',
    include_directories: test_inc, dependencies: reference_dep),
  suite: 'verify')
test('elastica-analytic',
  executable('test_elastica_analytic', 'test_elastica_analytic.c',
    include_directories: test_inc, dependencies: reference_dep),
  suite: 'verify')
