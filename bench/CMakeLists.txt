file(GLOB MPS_BENCHES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(bench_src IN LISTS MPS_BENCHES)
    get_filename_component(bench_name ${bench_src} NAME_WE)
    add_executable(${bench_name} ${bench_src})
    target_link_libraries(${bench_name} PRIVATE mps benchmark::benchmark)
    set_target_properties(${bench_name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
    # The programs that run the damBreak tutorial find it in the source tree.
    target_compile_definitions(${bench_name} PRIVATE MPS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
