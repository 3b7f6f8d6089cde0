# `cmake --install` installs the derivcheck binary and a CMake package for course repositories:
#   <prefix>/bin/derivcheck
#   <prefix>/lib/cmake/derivcheck/{derivcheckConfig,derivcheckConfigVersion,derivcheckTargets*,
#                                  DerivcheckTests,DerivcheckExpectFail}.cmake
# The layer libraries are static and internal, so no library or header is installed.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(DERIVCHECK_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/derivcheck"
    CACHE STRING "Where the derivcheck CMake package is installed, relative to the prefix")

install(TARGETS derivcheck EXPORT derivcheckTargets RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
install(EXPORT derivcheckTargets NAMESPACE derivcheck:: DESTINATION "${DERIVCHECK_INSTALL_CMAKEDIR}")

configure_package_config_file(cmake/derivcheckConfig.cmake.in
                              "${PROJECT_BINARY_DIR}/derivcheckConfig.cmake"
                              INSTALL_DESTINATION "${DERIVCHECK_INSTALL_CMAKEDIR}")
# SameMinorVersion: while derivcheck is 0.x, a minor release may change the language or
# derivcheck_add_tests(), so find_package(derivcheck 0.1) accepts 0.1.x and not 0.2 (with
# SameMajorVersion it would accept any 0.y). ARCH_INDEPENDENT: a consumer runs the binary and
# links nothing, so its pointer size is irrelevant (and a LANGUAGES NONE project has none).
write_basic_package_version_file("${PROJECT_BINARY_DIR}/derivcheckConfigVersion.cmake"
                                 COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES "${PROJECT_BINARY_DIR}/derivcheckConfig.cmake"
              "${PROJECT_BINARY_DIR}/derivcheckConfigVersion.cmake"
              cmake/DerivcheckTests.cmake
              cmake/DerivcheckExpectFail.cmake
        DESTINATION "${DERIVCHECK_INSTALL_CMAKEDIR}")
