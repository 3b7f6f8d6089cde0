# Run by CTest for derivcheck_add_tests(... EXPECT fail):
#   cmake "-DDERIVCHECK_COMMAND=<derivcheck>;check;...;<file>" -P DerivcheckExpectFail.cmake
# Passes only when derivcheck exits 1 (some block did not meet its expectation). Exit 0 means
# the file now meets its expectations (time to drop EXPECT fail); 2, 3 (a limit: not decided),
# 65 and 70 are a broken test, never the expected failure, which is why this is not CTest's
# WILL_FAIL.
if(NOT DERIVCHECK_COMMAND)
  message(FATAL_ERROR "DerivcheckExpectFail.cmake: set -DDERIVCHECK_COMMAND=<derivcheck>;<args>")
endif()
string(REPLACE ";" " " shown "${DERIVCHECK_COMMAND}")
message("${shown}")
execute_process(COMMAND ${DERIVCHECK_COMMAND} RESULT_VARIABLE code)
if(code STREQUAL "1")
  message("derivcheck exited 1 (expectations not met), as EXPECT fail says: test passes")
elseif(code STREQUAL "0")
  message(FATAL_ERROR "derivcheck exited 0: every block now meets its expectation, "
                      "but the test says EXPECT fail (drop it)")
else()
  message(FATAL_ERROR "derivcheck exited ${code}: not the expected failure "
                      "(2 usage, 3 a step hit a limit, 65 bad input, 70 internal error; see derivcheck check --help)")
endif()
