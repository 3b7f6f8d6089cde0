# Renderings of the result tree (console, JSON, JUnit, LaTeX), and writing them to files
# atomically.
add_library(derivcheck_report
  console.cpp
  gcc_report.cpp
  summary.cpp
  json_report.cpp
  junit_report.cpp
  atomic_file.cpp
  atomic_directory.cpp
  output_file.cpp
  latex/escape.cpp
  latex/tex_text.cpp
  latex/tex_names.cpp
  latex/tex_expr.cpp
  latex/tex_poly.cpp
  latex/tex_width.cpp
  latex/step_lines.cpp
  latex/beamer_document.cpp
  latex/tex_form.cpp
  latex/tex_source_condition.cpp
  latex/latex_document.cpp)
add_library(derivcheck::report ALIAS derivcheck_report)
target_link_libraries(derivcheck_report PUBLIC derivcheck::check
                                        PRIVATE nlohmann_json::nlohmann_json pugixml::pugixml)
derivcheck_target_settings(derivcheck_report)
