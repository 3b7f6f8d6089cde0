# A course repository whose slide derivations are re-proved on every push: one CTest test per
# .deriv file in derivations/, each also writing a JUnit file to build/derivcheck-junit/.
cmake_minimum_required(VERSION 3.21)
# No compiler: a course repository only runs the installed derivcheck binary.
project(course LANGUAGES NONE)

find_package(derivcheck 0.1 REQUIRED)
enable_testing()
derivcheck_add_tests(DIRECTORY derivations REPORT junit)
