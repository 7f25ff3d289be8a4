# libFuzzer targets for the readers of user input: the YAML dictionary reader and the VTU
# particle reader. Clang only (libFuzzer ships with clang).
#
# Two ways in:
#  - standalone, the way tests/fuzz/run builds it, with no change to the project's own files:
#      cmake -S tests/fuzz -B build/fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ \
#            -DCMAKE_C_COMPILER=clang
#    This directory is then the top level: it sets the sanitizer flags and adds the whole project
#    below it (tests and benchmarks off), so libmps is built instrumented.
#  - from the top-level CMakeLists.txt with -DMPS_FUZZ=ON, which sets the same flags itself.
if(CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
    cmake_minimum_required(VERSION 3.25)
    project(mpsFoamFuzz LANGUAGES C CXX)
    if(NOT CMAKE_BUILD_TYPE)
        # Optimised, with the debug information that makes sanitizer reports readable.
        set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
    endif()
    set(MPS_BUILD_TESTS OFF CACHE BOOL "Build the tests" FORCE)
    set(MPS_BUILD_BENCHMARKS OFF CACHE BOOL "Build the benchmarks" FORCE)
    # Everything in the project gets coverage instrumentation and the sanitizers; only the fuzz
    # targets below link libFuzzer's main. UBSan findings abort, so libFuzzer sees them as crashes.
    add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                        -fno-omit-frame-pointer)
    add_link_options(-fsanitize=address,undefined)
    add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../.. mpsFoam)
    set(MPS_FUZZ_OUTPUT_DIR ${CMAKE_BINARY_DIR}/bin)
else()
    set(MPS_FUZZ_OUTPUT_DIR ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
endif()

if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "tests/fuzz needs clang (libFuzzer): configure with "
                        "-DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang")
endif()

foreach(fuzz_name DictionaryFuzz VtuReaderFuzz)
    add_executable(${fuzz_name} ${CMAKE_CURRENT_SOURCE_DIR}/${fuzz_name}.cpp
                                ${CMAKE_CURRENT_SOURCE_DIR}/FuzzInput.cpp)
    target_compile_features(${fuzz_name} PRIVATE cxx_std_20)
    # The project's warnings (set in the top-level directory, which standalone is below this one).
    target_compile_options(${fuzz_name} PRIVATE -Wall -Wextra -Wpedantic
                                                -fsanitize=fuzzer,address,undefined)
    target_link_options(${fuzz_name} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(${fuzz_name} PRIVATE mps)
    set_target_properties(${fuzz_name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${MPS_FUZZ_OUTPUT_DIR})
endforeach()
# The VTU target quiets VTK's output window (messages the reader does not observe).
find_package(VTK 9 REQUIRED COMPONENTS CommonCore)
target_link_libraries(VtuReaderFuzz PRIVATE VTK::CommonCore)
