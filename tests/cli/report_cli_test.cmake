# The CLI's --report end to end: runs the built derivcheck on the fixtures in tests/cli and
# checks exit codes, messages, and that the reports exist, parse and validate (report_probe).
# Run by CTest as: cmake -DDERIVCHECK=... -DPROBE=... -DSOURCE_DIR=... -DWORK_DIR=... -P this
cmake_minimum_required(VERSION 3.21)
foreach(var DERIVCHECK PROBE SOURCE_DIR WORK_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "${var} is not set")
  endif()
endforeach()
set(fixtures "${SOURCE_DIR}/tests/cli")
set(schema "${SOURCE_DIR}/docs/report.schema.json")
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

# Runs derivcheck with the arguments; sets rc, out, err.
function(derivcheck)
  execute_process(COMMAND "${DERIVCHECK}" ${ARGN} RESULT_VARIABLE r OUTPUT_VARIABLE o ERROR_VARIABLE e)
  set(rc "${r}" PARENT_SCOPE)
  set(out "${o}" PARENT_SCOPE)
  set(err "${e}" PARENT_SCOPE)
endfunction()

function(expect_rc what expected)
  if(NOT rc STREQUAL "${expected}")
    message(FATAL_ERROR "${what}: exit code ${rc}, expected ${expected}\nstdout:\n${out}\nstderr:\n${err}")
  endif()
endfunction()

# Checks a report with report_probe; `expected` is the counts it must print.
function(expect_report kind file expected)
  if(NOT EXISTS "${file}")
    message(FATAL_ERROR "${file} was not written")
  endif()
  if(kind STREQUAL "json")
    execute_process(COMMAND "${PROBE}" json "${file}" "${schema}" RESULT_VARIABLE r OUTPUT_VARIABLE o ERROR_VARIABLE e)
  else()
    execute_process(COMMAND "${PROBE}" junit "${file}" RESULT_VARIABLE r OUTPUT_VARIABLE o ERROR_VARIABLE e)
  endif()
  string(STRIP "${o}" o)
  if(NOT r EQUAL 0 OR NOT o STREQUAL "${expected}")
    message(FATAL_ERROR "${file}: report_probe ${kind} exited ${r}, printed '${o}', expected '${expected}'\n${e}")
  endif()
endfunction()

function(expect_no_temporary_files)
  file(GLOB_RECURSE left "${WORK_DIR}/*.tmp.*")
  if(left)
    message(FATAL_ERROR "temporary files left behind: ${left}")
  endif()
endfunction()

# 1. A directory with a failing block and a syntax error: exit 65, both reports, every file.
derivcheck(check --report "json=${WORK_DIR}/all.json" --report "junit=${WORK_DIR}/all.xml" "${fixtures}/reports")
expect_rc("check tests/cli/reports" 65)
expect_report(json "${WORK_DIR}/all.json" "files=2 blocks=5 met=3")
expect_report(junit "${WORK_DIR}/all.xml" "tests=6 failures=1 errors=2")
file(READ "${WORK_DIR}/all.json" json)
string(JSON format GET "${json}" format)
string(JSON seed GET "${json}" seed)
if(NOT format STREQUAL "derivcheck-report" OR NOT seed STREQUAL "1")
  message(FATAL_ERROR "all.json: format '${format}', seed '${seed}'")
endif()

# 2. --report before the paths does not swallow them; an old report is replaced whole.
file(WRITE "${WORK_DIR}/one.json" "not json, and longer than nothing")
derivcheck(check --report "json=${WORK_DIR}/one.json" "${fixtures}/reports/mixed.deriv" --report "junit=${WORK_DIR}/one.xml")
expect_rc("check mixed.deriv" 1)
expect_report(json "${WORK_DIR}/one.json" "files=1 blocks=3 met=2")
expect_report(junit "${WORK_DIR}/one.xml" "tests=3 failures=1 errors=0")

# 3. Characters that XML cannot hold, quoted in diagnostics, still give valid reports; a file
# that is not UTF-8 is not read (E501) and gives valid reports too.
derivcheck(check --report "json=${WORK_DIR}/control.json" --report "junit=${WORK_DIR}/control.xml" "${fixtures}/bytes/control.deriv")
expect_rc("check control.deriv" 65)
expect_report(json "${WORK_DIR}/control.json" "files=1 blocks=1 met=0")
expect_report(junit "${WORK_DIR}/control.xml" "tests=2 failures=0 errors=2")
derivcheck(check --report "json=${WORK_DIR}/bytes.json" --report "junit=${WORK_DIR}/bytes.xml" "${fixtures}/bytes/bytes.deriv")
expect_rc("check bytes.deriv" 65)
if(NOT out MATCHES "bytes\\.deriv: error: cannot read file: not UTF-8 \\(line 1, column 30\\) \\[E501\\]")
  message(FATAL_ERROR "check bytes.deriv: stdout '${out}'")
endif()
expect_report(json "${WORK_DIR}/bytes.json" "files=1 blocks=0 met=0")
expect_report(junit "${WORK_DIR}/bytes.xml" "tests=1 failures=0 errors=1")

# 4. A run that finds no .deriv file still writes (empty) reports.
file(MAKE_DIRECTORY "${WORK_DIR}/empty")
derivcheck(check --report "json=${WORK_DIR}/none.json" --report "junit=${WORK_DIR}/none.xml" "${WORK_DIR}/empty")
expect_rc("check an empty directory" 65)
expect_report(json "${WORK_DIR}/none.json" "files=0 blocks=0 met=0")
expect_report(junit "${WORK_DIR}/none.xml" "tests=0 failures=0 errors=0")

# 5. An unknown report kind is a usage error, before anything is checked or written.
derivcheck(check --report "xml=${WORK_DIR}/x.xml" "${fixtures}/reports/mixed.deriv")
expect_rc("--report xml=" 2)
if(NOT err MATCHES "unknown report kind 'xml'" OR EXISTS "${WORK_DIR}/x.xml" OR NOT out STREQUAL "")
  message(FATAL_ERROR "--report xml=: stdout '${out}', stderr '${err}'")
endif()
derivcheck(check --report "json" "${fixtures}/reports/mixed.deriv")
expect_rc("--report json (no file)" 2)

# 6. A report that cannot be written: E502 and exit 65; the other report is still written.
derivcheck(check --report "json=${WORK_DIR}/missing/r.json" --report "junit=${WORK_DIR}/written.xml"
           "${fixtures}/reports/mixed.deriv")
expect_rc("--report into a missing directory" 65)
if(NOT err MATCHES "derivcheck: error: cannot write [^\n]*/missing/r\\.json: No such file or directory \\[E502\\]")
  message(FATAL_ERROR "--report into a missing directory: stderr '${err}'")
endif()
if(EXISTS "${WORK_DIR}/missing")
  message(FATAL_ERROR "the missing directory was created")
endif()
expect_report(junit "${WORK_DIR}/written.xml" "tests=3 failures=1 errors=0")

expect_no_temporary_files()
