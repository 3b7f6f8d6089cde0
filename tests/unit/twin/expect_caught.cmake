# A sabotaged build of the twin guard must fail, and fail where the guard looks: an assertion
# on internal_errors, with Catch's summary printed (a crash prints no summary).
# -DTEST=<sabotaged test executable>
execute_process(COMMAND "${TEST}" "[twin-guard]" OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
if(rc EQUAL 0)
  message(FATAL_ERROR "the sabotaged build passed the twin guard: the guard does not detect it\n${out}${err}")
endif()
if(NOT out MATCHES "internal_errors\\.empty\\(\\)" OR NOT out MATCHES "test cases:[^\n]*failed")
  message(FATAL_ERROR "the sabotaged build failed, but not on the guard's assertion (rc ${rc})\n${out}${err}")
endif()
message(STATUS "caught as expected (rc ${rc})")
