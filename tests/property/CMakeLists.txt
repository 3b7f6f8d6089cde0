# The grammar-aware property test (tests/property/README.md): a standalone generator + runner
# that checks random claims of known truth through the derivcheck binary.
add_executable(derivcheck_property property.cpp gen.cpp)
target_link_libraries(derivcheck_property PRIVATE nlohmann_json::nlohmann_json)
derivcheck_target_settings(derivcheck_property)
add_dependencies(derivcheck_property derivcheck)

# A few hundred claims with a fixed seed (a few minutes on the 2-core machine); scripts/property
# runs more. Failing inputs go to build/property-failures/.
add_test(NAME property_claims
         COMMAND derivcheck_property --derivcheck $<TARGET_FILE:derivcheck> --seed 1 --count 300
                 --timeout 20 --failures ${CMAKE_BINARY_DIR}/property-failures)
set_tests_properties(property_claims PROPERTIES LABELS slow TIMEOUT 900)
