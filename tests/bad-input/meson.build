# bad-input suite: malformed scenes that `ancf run` must reject with exit status 2 and exactly
# the line in cases/NAME.expected on stderr; plus the loader's unit test (suite 'unit').
# Both run in the source root so the file names in the messages are the stable relative ones.
# Refresh the .expected files after a deliberate message change with
#   ANCF_UPDATE_EXPECTED=1 meson test -C build --suite bad-input   (then review git diff)

bad_input_cases = [
  'syntax_missing_comma', 'syntax_truncated', 'syntax_trailing_garbage', 'too_deep',
  'not_an_object', 'unknown_key_top', 'unknown_key_nested', 'unknown_key_support',
  'duplicate_key', 'wrong_type_elements', 'wrong_type_section', 'wrong_type_point',
  'neg_E', 'zero_EA', 'neg_EI', 'zero_elements', 'fractional_elements', 'too_many_elements',
  'missing_beam', 'missing_section', 'missing_height', 'name_too_long',
  'bad_formulation', 'bad_strain', 'svk_with_strain', 'svk_resultant', 'mixed_section',
  'bad_geometry_type', 'geometry_key_of_other_type', 'degenerate_line', 'arc_zero_sweep',
  'circle_two_elements',
  'at_node_out_of_range', 'at_s_beyond_length', 'at_unknown_name', 'at_node_and_s',
  'bad_support_type', 'bad_fix_coordinate', 'bad_fix_duplicate', 'bad_fix_empty',
  'bad_load_type', 'force_value_length', 'non_finite_value', 'gravity_without_mass',
  'bad_tolerance', 'bad_linear_solver',
  'arc_zero_radius', 'arc_sweep_beyond_360', 'load_s_outside_arc',
  'path_displacement_without_control', 'path_control_fixed', 'path_no_loads',
  'path_lu_without_inertia', 'path_unknown_key',
  'eigen_bad_about', 'eigen_zero_modes', 'eigen_positive_shift', 'eigen_no_mass',
  'eigen_buckling_no_load', 'eigen_nothing', 'eigen_unknown_key', 'eigen_bad_load_path',
  'eigen_bad_solver', 'eigen_buckling_not_bool',
  'dyn_dt_zero', 'dyn_dt_negative', 'dyn_dt_missing', 'dyn_t_end_negative',
  'dyn_output_every_below_dt', 'dyn_rho_inf_range', 'dyn_bad_integrator', 'dyn_bad_newton',
  'dyn_unknown_key', 'dyn_adaptive_explicit', 'dyn_adaptive_not_bool', 'dyn_velocity_key',
  'dyn_points_off_beam', 'dyn_massless',
  # issue 8: limits instead of allocation failures or overflow, non-JSON numbers, long input
  'elements_int_max', 'elements_1e12', 'elements_beyond_int64', 'long_number',
  'nan_literal', 'infinity_literal', 'E_overflow', 'section_overflow', 'arc_start_angle_huge',
  'dyn_too_many_steps', 'long_line', 'long_description', 'long_key', 'long_string_value',
  # issue 9: the accuracy key
  'accuracy_not_object', 'accuracy_wrong_type', 'accuracy_negative_tolerance', 'accuracy_missing_tolerance',
  'accuracy_unknown_quantity', 'accuracy_unknown_key', 'accuracy_quantity_study',
  'accuracy_node_position', 'accuracy_dt_key_static', 'accuracy_max_below_start',
  'accuracy_dynamic_both_missing', 'accuracy_none_elements_missing',
]

long_word = 'x' # 2^14 = 16384 bytes, for an override far longer than any buffer
foreach i : range(14)
  long_word += long_word
endforeach

# [name, --set arguments] applied to the valid good.json; expected lines in overrides/NAME.expected
bad_input_overrides = [
  ['set_zero_elements', ['beam.elements=0']],
  ['set_bad_formulation', ['beam.formulation=berzeri']],
  ['set_unknown_key', ['beam.elemnts=32']],
  ['set_no_equals', ['beam.elements']],
  ['set_bad_path', ['loads[x].value=[0, 1]']],
  ['set_past_end', ['loads[3].value=[0, 1]']],
  ['set_not_an_object', ['beam.elements.count=3']],
  ['set_invalid_json', ['beam.section={"E": 1']],
  ['set_non_finite', ['loads[0].value=[0, 1e999]']],
  ['set_svk_resultants', ['beam.section={"EA": 2.07e9, "EI": 1.725e6}',
                          'beam.formulation=st-venant-kirchhoff']],
  ['set_circle_keeps_line_keys', ['beam.geometry.type=circle']],
  ['set_unsupported_study', ['study.type=dynamic']],
  ['set_elements_1e12', ['beam.elements=1e12']],
  ['set_elements_overflow', ['beam.elements=1e999']],
  ['set_long_value', ['beam.formulation=' + long_word]],
]

case_dir = 'tests/bad-input/cases'
test_scene_io = executable('test_scene_io', 'test_scene_io.c',
  include_directories: test_inc, dependencies: io_dep)
case_files = []
foreach c : bad_input_cases
  case_files += case_dir / c + '.json'
endforeach
test('scene_io', test_scene_io,
  args: ['tests/bad-input/good.json'] + case_files,
  workdir: meson.project_source_root(),
  suite: 'unit')

if is_variable('ancf_exe')
  sh = find_program('sh')
  run_case = meson.current_source_dir() / 'run_case.sh'
  foreach c : bad_input_cases
    test(c, sh,
      args: [run_case, ancf_exe, case_dir / c + '.json', case_dir / c + '.expected'],
      workdir: meson.project_source_root(),
      suite: 'bad-input')
  endforeach
  foreach o : bad_input_overrides
    set_args = []
    foreach s : o[1]
      set_args += ['--set', s]
    endforeach
    test(o[0], sh,
      args: [run_case, ancf_exe, 'tests/bad-input/good.json',
             'tests/bad-input/overrides' / o[0] + '.expected'] + set_args,
      workdir: meson.project_source_root(),
      suite: 'bad-input')
  endforeach
  # a scene path that is a directory, an unreadable scene file (chmod 000; as root run as the
  # user nobody, or skipped), the dynamic study's CSV where it cannot be written
  test('scene_is_directory', sh,
    args: [run_case, ancf_exe, 'tests/bad-input/cases', 'tests/bad-input/special/scene_is_directory.expected'],
    workdir: meson.project_source_root(),
    suite: 'bad-input')
  test('scene_unreadable', sh,
    args: [meson.current_source_dir() / 'run_unreadable.sh', ancf_exe, 'tests/bad-input/good.json'],
    workdir: meson.project_source_root(),
    suite: 'bad-input')
  test('dyn_csv_unwritable', sh,
    args: [meson.current_source_dir() / 'run_csv_unwritable.sh', ancf_exe, 'tests/bad-input/dyn_csv.json'],
    workdir: meson.project_source_root(),
    suite: 'bad-input')
  # an explicit step above the stability limit: warned, run, stopped cleanly (exit status 1)
  test('dyn_explicit_unstable', sh,
    args: [meson.current_source_dir() / 'run_unstable.sh', ancf_exe,
           case_dir / 'dyn_explicit_unstable.json'],
    workdir: meson.project_source_root(),
    suite: 'bad-input')
else
  warning('ancf_exe is not defined: the bad-input suite is not registered')
endif
