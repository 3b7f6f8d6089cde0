# The same files and seed give the same report, byte for byte, in every run: the console, the
# JSON report (whole residuals and conditions, which the console shortens) and the LaTeX. Each
# run is a new process with its own address-space layout, and GiNaC orders terms by hashes of
# type addresses, so anything that iterates in GiNaC's order (sample points, Groebner variable
# orders, printed sums, the fractions normal() gives expressions with roots and sines) shows up
# here as a difference between runs. The JSON's timings are the one thing that may differ.
# -DDERIVCHECK=<binary> -DSOURCE_DIR=<repo> -DWORK_DIR=<scratch>
file(MAKE_DIRECTORY "${WORK_DIR}")

# runs derivcheck with ARGN, fails unless it exits with 0, sets the output variable to stdout
function(run_derivcheck run output)
  execute_process(COMMAND "${DERIVCHECK}" ${ARGN}
                  OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "run ${run}: derivcheck ${ARGN} exited with ${rc}\n${out}${err}")
  endif()
  set(${output} "${out}" PARENT_SCOPE)
endfunction()

# fails unless text equals run 1's text of the same kind
function(expect_same run kind text)
  if(run EQUAL 1)
    file(WRITE "${WORK_DIR}/run1.${kind}" "${text}")
    return()
  endif()
  file(READ "${WORK_DIR}/run1.${kind}" first)
  if(NOT text STREQUAL first)
    file(WRITE "${WORK_DIR}/run${run}.${kind}" "${text}")
    message(FATAL_ERROR "run ${run} wrote another ${kind} than run 1: diff ${WORK_DIR}/run1.${kind} ${WORK_DIR}/run${run}.${kind}")
  endif()
endfunction()

foreach(run RANGE 1 4)
  run_derivcheck(${run} console check --certificate --color never "${SOURCE_DIR}/derivations"
                 --report "json=${WORK_DIR}/report.json")
  expect_same(${run} console "${console}")
  file(READ "${WORK_DIR}/report.json" json)
  string(REGEX REPLACE "\"seconds\": [-0-9.eE+]+" "\"seconds\": 0" json "${json}")
  expect_same(${run} json "${json}")
  if(run LESS_EQUAL 2)
    run_derivcheck(${run} tex latex "${SOURCE_DIR}/derivations" -o -)
    expect_same(${run} tex "${tex}")
  endif()
endforeach()
