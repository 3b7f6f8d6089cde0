# The same verdict whatever the seed (issue 10, section 4): the bundled corpus and the
# assumption-heavy files here, checked under seeds 1-20, give the same verdict for every step
# and the same exit code, which must be 0 (every block as expected; never 70). Counterexamples
# may differ between seeds, and "(numerically)" with them; verdicts may not.
# -DDERIVCHECK=<binary> -DSOURCE_DIR=<repo> -DWORK_DIR=<scratch> [-DSEEDS=20]
if(NOT SEEDS)
  set(SEEDS 20)
endif()
file(MAKE_DIRECTORY "${WORK_DIR}")
set(first "")
foreach(seed RANGE 1 ${SEEDS})
  execute_process(COMMAND "${DERIVCHECK}" check --color never --seed ${seed} "${SOURCE_DIR}/derivations" "${SOURCE_DIR}/tests/seeds"
                  OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
  # one line per file and per step: "path: title" and "step N, path:line:col: verdict"
  string(REGEX MATCHALL "(step [0-9]+, )?[^ \n]*\\.deriv(:[0-9]+:[0-9]+: [a-z]+|[^\n]*)" items "${out}")
  string(REPLACE ";" "\n" verdicts "${items}")
  set(verdicts "exit ${rc}\n${verdicts}\n")
  file(WRITE "${WORK_DIR}/seed${seed}.txt" "${verdicts}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "seed ${seed}: derivcheck check exited with ${rc}\n${out}${err}")
  endif()
  if(seed EQUAL 1)
    set(first "${verdicts}")
  elseif(NOT verdicts STREQUAL first)
    message(FATAL_ERROR "seed ${seed} gives other verdicts than seed 1: diff ${WORK_DIR}/seed1.txt ${WORK_DIR}/seed${seed}.txt")
  endif()
endforeach()
