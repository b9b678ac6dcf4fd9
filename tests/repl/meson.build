# repl suite: transcripts of REPL commands (NAME.ancf run as `ancf --echo < NAME.ancf`, output
# compared with NAME.expected: tokens equal, numbers to a relative 1e-6, '*' matches any
# token), malformed commands one by one through `ancf -c` (exit status 2 and exactly the
# lines in bad/NAME.expected on stderr), the command-line forms, and an interactive session
# driven through tmux. Refresh the expected files after a deliberate change with
#   ANCF_UPDATE_EXPECTED=1 meson test -C build --suite repl   (then review git diff)

compare_transcript = executable('compare_transcript', 'compare_transcript.c', dependencies: m_dep)

test('static_stepper', executable('test_static_stepper', 'test_static_stepper.c',
  include_directories: test_inc, dependencies: [io_dep, solve_dep]),
  workdir: meson.project_source_root(), suite: 'unit')

if is_variable('ancf_exe')
  sh = find_program('sh')
  transcripts = ['help', 'solve', 'step', 'set', 'reference', 'export', 'save', 'quit', 'errors', 'eigen', 'path', 'dynamic']
  foreach t : transcripts
    test('transcript-' + t, sh,
      args: [files('run_transcript.sh'), ancf_exe, compare_transcript, meson.project_source_root(),
             meson.current_source_dir(), t],
      suite: 'repl')
  endforeach

  # [name, command]: each must fail with exit status 2 and the lines in bad/NAME.expected
  bad_commands = [
    ['unknown_command', 'sovle'],
    ['unknown_command_far', 'xyzzy'],
    ['set_nothing', 'set'],
    ['set_no_value', 'set beam.elements'],
    ['set_zero_elements', 'set beam.elements 0'],
    ['set_fractional', 'set beam.elements 2.5'],
    ['set_word_for_number', 'set beam.elements ten'],
    ['set_misspelt_key', 'set beam.elemnts 32'],
    ['set_bad_formulation', 'set beam.formulation berzeri'],
    ['set_negative_E', 'set beam.section.E -1'],
    ['set_bad_tolerance', 'set study.tolerance 2'],
    ['set_bad_solver', 'set study.linear_solver mumps'],
    ['set_short_vector', 'set loads[0].value [0]'],
    ['set_unbalanced', 'set loads[0].value [0, 1'],
    ['set_past_end', 'set loads[3].value [0, 1]'],
    ['set_bad_path', 'set loads[x].value [0, 1]'],
    ['set_not_object', 'set beam.elements.count 3'],
    ['set_node_out_of_range', 'set supports[0].at {"node": 99}'],
    ['set_unterminated', 'set name "unterminated'],
    ['unset_nothing', 'unset beam.formulation'],
    ['show_misspelt', 'show beam.elemnts'],
    ['probe_nothing', 'probe'],
    ['probe_node_range', 'probe node 17'],
    ['probe_off_beam', 'probe s 2.5'],
    ['probe_unknown', 'probe tip'],
    ['step_zero', 'step 0'],
    ['print_fields_one', 'print fields 1'],
    ['export_format', 'export pdf out.pdf'],
    ['export_no_file', 'export csv'],
    ['save_no_file', 'save'],
    ['load_missing', 'load missing.json'],
    ['solve_argument', 'solve now'],
    ['eigen_zero', 'eigen 0'],
    ['eigen_fraction', 'eigen 2.5'],
    ['eigen_word', 'eigen many'],
    ['eigen_two_counts', 'eigen 3 4'],
    ['path_argument', 'path now'],
    ['path_dynamic', 'set study {"type": "dynamic", "dt": 0.001, "t_end": 0.003}; path'],
    ['run_until_static', 'run until 1'],
    ['run_until_no_time', 'set study {"type": "dynamic", "dt": 0.001, "t_end": 0.003}; run until'],
    ['run_until_negative', 'set study {"type": "dynamic", "dt": 0.001, "t_end": 0.003}; run until -1'],
    ['run_until_word', 'set study {"type": "dynamic", "dt": 0.001, "t_end": 0.003}; run until soon'],
    ['study_no_kind', 'study'],
    ['study_unknown_kind', 'study convergense'],
    ['study_bad_quantity', 'study convergence --quantity tip.z'],
    ['study_quantity_study', 'study convergence --quantity frequency:2'],
    ['study_bad_elements', 'study convergence --elements 4,,8'],
    ['study_zero_elements', 'study convergence --elements 0,4'],
    ['study_dt_static', 'study convergence --dt 1e-3'],
    ['study_integrators_static', 'study work-precision --integrators explicit'],
    ['study_bad_formulation', 'study convergence --formulations proposed,greenish'],
    ['study_bad_repeat', 'study work-precision --repeat 0'],
    ['study_unknown_option', 'study convergence --fast'],
    ['study_missing_value', 'study convergence --quantity'],
    ['study_samples', 'study convergence --samples 3'],
    ['study_bad_set', 'study convergence --set beam.elements=-3'],
  ]
  foreach b : bad_commands
    test('bad-' + b[0], sh,
      args: [files('run_bad.sh'), ancf_exe, meson.current_source_dir() / 'bad' / b[0] + '.expected', b[1]],
      suite: 'repl')
  endforeach

  test('cli', sh, args: [files('cli_test.sh'), ancf_exe, meson.project_source_root()], suite: 'repl')
  test('tmux', sh, args: [files('tmux_test.sh'), ancf_exe], suite: 'repl', timeout: 180)
endif
