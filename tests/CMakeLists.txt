# Unit tests: one executable for all of tests/unit, each TEST registered with ctest.
file(GLOB MPS_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(mpsUnitTests ${MPS_UNIT_TESTS})
target_link_libraries(mpsUnitTests PRIVATE mps GTest::gtest GTest::gtest_main)
target_compile_definitions(mpsUnitTests PRIVATE
    MPS_TEST_CASES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/cases"
    MPS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
include(GoogleTest)
gtest_discover_tests(mpsUnitTests DISCOVERY_TIMEOUT 60)

# Tests that run the real applications on cases in tests/cases (bad input, tutorials).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cases/CMakeLists.txt)
    add_subdirectory(cases)
endif()

# Regression tests: short runs of small cases through the library (generator + solver), compared
# with exact or reduced quantities.
file(GLOB MPS_REGRESSION_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/regression/*.cpp)
if(MPS_REGRESSION_TESTS)
    add_executable(mpsRegressionTests ${MPS_REGRESSION_TESTS})
    target_link_libraries(mpsRegressionTests PRIVATE mps GTest::gtest GTest::gtest_main)
    target_compile_definitions(mpsRegressionTests PRIVATE MPS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    gtest_discover_tests(mpsRegressionTests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endif()
