# Locates hypre (Debian's libhypre-dev, which ships no CMake package config)
# and the MPI it is built with, and defines, when a test program links:
#
#   Global_conformal_parameterization::HYPRE  an INTERFACE IMPORTED target
#       carrying hypre's and MPI's include directories and libraries and the
#       compile definition CGAL_GCP_HAS_HYPRE=1, for Hypre_amg_solver_traits.h;
#   GCP_HYPRE_FOUND                            TRUE or FALSE.
#
# Used by the project's top-level CMakeLists.txt and by the installed
# Global_conformal_parameterizationConfig.cmake.

if(TARGET Global_conformal_parameterization::HYPRE)
  set(GCP_HYPRE_FOUND TRUE)
  return()
endif()

set(GCP_HYPRE_FOUND FALSE)
find_path(GCP_HYPRE_INCLUDE_DIR HYPRE.h PATH_SUFFIXES hypre)
find_library(GCP_HYPRE_LIBRARY NAMES HYPRE)
mark_as_advanced(GCP_HYPRE_INCLUDE_DIR GCP_HYPRE_LIBRARY)
if(NOT GCP_HYPRE_INCLUDE_DIR OR NOT GCP_HYPRE_LIBRARY)
  return()
endif()
find_package(MPI QUIET COMPONENTS CXX)
if(NOT MPI_CXX_FOUND)
  return()
endif()

include(CheckCXXSourceCompiles)
include(CMakePushCheckState)
string(MAKE_C_IDENTIFIER "${GCP_HYPRE_LIBRARY}_${MPI_CXX_LIBRARIES}" _gcp_hypre_key)
cmake_push_check_state(RESET)
set(CMAKE_REQUIRED_QUIET TRUE)
set(CMAKE_REQUIRED_INCLUDES "${GCP_HYPRE_INCLUDE_DIR}" ${MPI_CXX_INCLUDE_DIRS})
set(CMAKE_REQUIRED_LIBRARIES "${GCP_HYPRE_LIBRARY}" ${MPI_CXX_LIBRARIES})
check_cxx_source_compiles([=[
#include <HYPRE.h>
#include <HYPRE_parcsr_ls.h>
#include <mpi.h>
int main()
{
  HYPRE_Solver solver;
  HYPRE_BoomerAMGCreate(&solver);
  HYPRE_BoomerAMGDestroy(solver);
  int running = 0;
  return MPI_Initialized(&running);
}
]=] GCP_HYPRE_LINKS_${_gcp_hypre_key})
cmake_pop_check_state()
if(NOT GCP_HYPRE_LINKS_${_gcp_hypre_key})
  if(NOT GCP_HYPRE_FIND_QUIETLY)
    message(STATUS "hypre: found ${GCP_HYPRE_LIBRARY} but a test program does not link; the AMG solver is disabled")
  endif()
  return()
endif()

add_library(Global_conformal_parameterization::HYPRE INTERFACE IMPORTED)
set_target_properties(Global_conformal_parameterization::HYPRE PROPERTIES
  INTERFACE_INCLUDE_DIRECTORIES "${GCP_HYPRE_INCLUDE_DIR};${MPI_CXX_INCLUDE_DIRS}"
  INTERFACE_LINK_LIBRARIES "${GCP_HYPRE_LIBRARY};${MPI_CXX_LIBRARIES}"
  INTERFACE_COMPILE_DEFINITIONS "CGAL_GCP_HAS_HYPRE=1")
set(GCP_HYPRE_FOUND TRUE)
unset(_gcp_hypre_key)
