# The package test: `cmake --install` this build into a temporary prefix, then build and test
# examples/course-repo against it with find_package, and again with derivcheck vendored by
# add_subdirectory (which rebuilds derivcheck: mostly ccache hits, see the top level). The
# vendored build gets this build's settings, so that its compile commands, and so its ccache
# keys, are the same.
add_test(NAME package/course-repo
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package_test.sh
                 ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} ${PROJECT_VERSION}
                 ${CMAKE_COMMAND} ${CMAKE_CTEST_COMMAND} ${CMAKE_GENERATOR}
                 -DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE}
                 -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
                 "-DCMAKE_CXX_FLAGS=${CMAKE_CXX_FLAGS}"
                 -DCMAKE_MAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}
                 -DDERIVCHECK_WERROR=${DERIVCHECK_WERROR}
                 -DDERIVCHECK_SANITIZE=${DERIVCHECK_SANITIZE})
# PROCESSORS 2: its builds and its CTest run use both cores, so CTest -j2 runs nothing beside it.
set_tests_properties(package/course-repo PROPERTIES LABELS "package;slow" TIMEOUT 900 PROCESSORS 2)
