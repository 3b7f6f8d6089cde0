# The same files and seed give the same report, byte for byte, in every run. Each run is a new
# process with its own address-space layout, and GiNaC orders terms by hashes of type
# addresses, so anything that iterates in GiNaC's order (sample points, Groebner variable
# orders, printed sums) shows up here as a difference between runs.
# -DDERIVCHECK=<binary> -DSOURCE_DIR=<repo> -DWORK_DIR=<scratch>
file(MAKE_DIRECTORY "${WORK_DIR}")
set(first "")
foreach(run RANGE 1 4)
  execute_process(COMMAND "${DERIVCHECK}" check --certificate --color never "${SOURCE_DIR}/derivations"
                  OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "run ${run}: derivcheck check exited with ${rc}\n${out}${err}")
  endif()
  if(run EQUAL 1)
    set(first "${out}")
    file(WRITE "${WORK_DIR}/run1.txt" "${out}")
  elseif(NOT out STREQUAL first)
    file(WRITE "${WORK_DIR}/run${run}.txt" "${out}")
    message(FATAL_ERROR "run ${run} printed something else than run 1: diff ${WORK_DIR}/run1.txt ${WORK_DIR}/run${run}.txt")
  endif()
endforeach()
