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

# hypre (BoomerAMG, linearSolvers/AMGPreconditioner.cpp) and the MPI it is built against (Debian's
# libhypre-dev: Open MPI, 32-bit HYPRE_Int). A required dependency, like CHOLMOD: Debian ships no
# CMake package or pkg-config file for hypre, so find it by hand and say what to install.
find_path(HYPRE_INCLUDE_DIR HYPRE_parcsr_ls.h PATH_SUFFIXES hypre)
find_library(HYPRE_LIBRARY HYPRE)
if(NOT HYPRE_INCLUDE_DIR OR NOT HYPRE_LIBRARY)
    message(FATAL_ERROR "hypre not found (HYPRE_parcsr_ls.h: ${HYPRE_INCLUDE_DIR}, libHYPRE: "
                        "${HYPRE_LIBRARY}): the AMG preconditioner needs it; install Debian's "
                        "libhypre-dev (etc/install-dependencies does) or set HYPRE_INCLUDE_DIR "
                        "and HYPRE_LIBRARY")
endif()
# MPI's C interface, called from C++ (no MPI C++ bindings: they are deprecated and unused).
set(MPI_CXX_SKIP_MPICXX ON)
find_package(MPI COMPONENTS CXX)
if(NOT MPI_CXX_FOUND)
    message(FATAL_ERROR "MPI not found: hypre is built against it; install Debian's "
                        "libhypre-dev, which pulls in libopenmpi-dev (etc/install-dependencies)")
endif()
target_include_directories(mps PRIVATE ${HYPRE_INCLUDE_DIR})
target_link_libraries(mps PRIVATE ${HYPRE_LIBRARY} MPI::MPI_CXX)
