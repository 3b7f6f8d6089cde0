derivcheck_unit_test(test_core
  SOURCES core/algebra_test.cpp core/theorem_test.cpp core/real_reasoning_test.cpp core/conditions_test.cpp core/fraction_test.cpp core/instance_test.cpp
  LIBS derivcheck::core)
# The trusted core stays small: its code lines under the limit src/core/README.md states (a
# ratchet at today's size; issue 11 asks for under 1,600).
add_test(NAME core_lines COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/core-lines --max 2614)  # a ratchet at today's size (issue 11: the target is 1,600; src/core/README.md says what that would take)
set_tests_properties(core_lines PROPERTIES LABELS unit)
derivcheck_unit_test(test_numeric
  SOURCES numeric/twin_test.cpp numeric/ball_test.cpp
  LIBS derivcheck::numeric)
derivcheck_unit_test(test_tape  # the compiled twin against the tree walk (on the corpus too), and spot
  SOURCES numeric/tape_test.cpp numeric/spot_test.cpp
  LIBS derivcheck::numeric derivcheck::sema)
derivcheck_unit_test(test_report
  SOURCES report/json_report_test.cpp report/junit_report_test.cpp report/atomic_file_test.cpp report/atomic_directory_test.cpp report/output_file_test.cpp
  LIBS derivcheck::report nlohmann_json::nlohmann_json pugixml::pugixml)
add_subdirectory(search)
derivcheck_unit_test(test_corpus
  SOURCES corpus/corpus_test.cpp
  LIBS derivcheck::check)
derivcheck_unit_test(test_syntax
  SOURCES syntax/parser_test.cpp
  LIBS derivcheck::syntax)
derivcheck_unit_test(test_check
  SOURCES check/checker_test.cpp check/read_input_test.cpp check/isolation_test.cpp check/numeric_soundness_test.cpp
          check/recognise_test.cpp check/step_result_test.cpp check/cited_step_test.cpp
          check/canonical_form_test.cpp check/text_printer_test.cpp
  LIBS derivcheck::check)
derivcheck_unit_test(test_latex
  SOURCES latex/tex_expr_test.cpp latex/tex_poly_test.cpp latex/one_order_test.cpp latex/rq_test.cpp latex/escape_test.cpp
          latex/golden_test.cpp latex/emit_test.cpp latex/step_lines_test.cpp latex/raw_tex_test.cpp
  LIBS derivcheck::report)
derivcheck_unit_test(test_expand
  SOURCES expand/expand_test.cpp expand/block_test.cpp
  LIBS derivcheck::expand_command)
derivcheck_unit_test(test_cli
  SOURCES cli/exit_codes_test.cpp cli/inputs_test.cpp
  LIBS derivcheck::cli)
add_subdirectory(twin)  # the twin guard and its sabotaged builds
derivcheck_unit_test(test_tex
  SOURCES tex/math_reader_test.cpp tex/displays_test.cpp tex/check_tex_test.cpp
  LIBS derivcheck::tex)
derivcheck_unit_test(test_language
  SOURCES sema/issue14_test.cpp sema/real_reasoning_test.cpp
  LIBS derivcheck::check)
