# Every folder holding a main.cpp is one application named after the folder.
file(GLOB_RECURSE MPS_APP_MAINS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/main.cpp)
foreach(app_main IN LISTS MPS_APP_MAINS)
    get_filename_component(app_dir ${app_main} DIRECTORY)
    get_filename_component(app_name ${app_dir} NAME)
    file(GLOB app_sources CONFIGURE_DEPENDS ${app_dir}/*.cpp)
    add_executable(${app_name} ${app_sources})
    target_link_libraries(${app_name} PRIVATE mps CLI11::CLI11)
endforeach()
