# libmps: every concept folder below contributes its sources; one shared library.
file(GLOB_RECURSE MPS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(mps SHARED ${MPS_SOURCES})
target_include_directories(mps PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mps
    PUBLIC Eigen3::Eigen fmt::fmt CLI11::CLI11
    PRIVATE yaml-cpp ${VTK_LIBRARIES})
if(OpenMP_CXX_FOUND)
    target_link_libraries(mps PUBLIC OpenMP::OpenMP_CXX)
endif()
vtk_module_autoinit(TARGETS mps MODULES ${VTK_LIBRARIES})

# CHOLMOD (SuiteSparse) for the direct pressure solver (linearSolvers/CholmodSolver.cpp, through
# Eigen's CholmodSupport). Debian's libsuitesparse-dev ships no CMake package, so find it by hand.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
find_library(SUITESPARSECONFIG_LIBRARY suitesparseconfig REQUIRED)
target_include_directories(mps PRIVATE ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(mps PRIVATE ${CHOLMOD_LIBRARY} ${SUITESPARSECONFIG_LIBRARY})
