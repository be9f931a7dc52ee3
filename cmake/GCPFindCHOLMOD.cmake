# Locates SuiteSparse CHOLMOD without relying on a CMake package config
# (Debian 12 ships none) and defines, when it is usable:
#
#   Global_conformal_parameterization::CHOLMOD  an INTERFACE IMPORTED target
#       carrying the include directory of cholmod.h, the libraries to link,
#       and the compile definition CGAL_GCP_HAS_CHOLMOD=1 (and, when the OpenMP
#       runtime's API links, that runtime and CGAL_GCP_HAS_OPENMP_RUNTIME=1;
#       the same with GCP_ for the names before 0.14);
#   GCP_CHOLMOD_FOUND                            TRUE or FALSE.
#
# A shared libcholmod normally brings its own dependencies (AMD, COLAMD,
# BLAS, LAPACK, ...). When linking it alone fails (a static libcholmod, or a
# build without recorded dependencies), the SuiteSparse companions and
# BLAS/LAPACK are added and the link is tried again.
#
# Used by the project's top-level CMakeLists.txt and by the installed
# Global_conformal_parameterizationConfig.cmake.

if(TARGET Global_conformal_parameterization::CHOLMOD)
  set(GCP_CHOLMOD_FOUND TRUE)
  return()
endif()

set(GCP_CHOLMOD_FOUND FALSE)

find_path(GCP_CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
find_library(GCP_CHOLMOD_LIBRARY NAMES cholmod libcholmod)
# The package sets SuiteSparse's allocator (SuiteSparse_config), which lives
# in libsuitesparseconfig.
find_library(GCP_SUITESPARSECONFIG_LIBRARY NAMES suitesparseconfig libsuitesparseconfig.so.5)
mark_as_advanced(GCP_CHOLMOD_INCLUDE_DIR GCP_CHOLMOD_LIBRARY GCP_SUITESPARSECONFIG_LIBRARY)

if(NOT GCP_CHOLMOD_INCLUDE_DIR OR NOT GCP_CHOLMOD_LIBRARY OR NOT GCP_SUITESPARSECONFIG_LIBRARY)
  return()
endif()

include(CheckCXXSourceCompiles)
include(CMakePushCheckState)

set(_gcp_cholmod_probe [=[
extern "C" {
#include <cholmod.h>
}
int main()
{
  int version[3];
  SuiteSparse_version(version);
  cholmod_common c;
  cholmod_start(&c);
  cholmod_sparse* A = cholmod_speye(2, 2, CHOLMOD_REAL, &c);
  cholmod_factor* L = cholmod_analyze(A, &c);
  cholmod_factorize(A, L, &c);
  cholmod_free_factor(&L, &c);
  cholmod_free_sparse(&A, &c);
  cholmod_finish(&c);
  return 0;
}
]=])

# The result variables are cached by check_cxx_source_compiles, keyed on the
# library paths, so a changed library is probed again.
string(MAKE_C_IDENTIFIER "${GCP_CHOLMOD_LIBRARY}_${GCP_SUITESPARSECONFIG_LIBRARY}" _gcp_cholmod_key)

cmake_push_check_state(RESET)
set(CMAKE_REQUIRED_QUIET TRUE)
set(CMAKE_REQUIRED_INCLUDES "${GCP_CHOLMOD_INCLUDE_DIR}")
set(CMAKE_REQUIRED_LIBRARIES "${GCP_CHOLMOD_LIBRARY}" "${GCP_SUITESPARSECONFIG_LIBRARY}")
check_cxx_source_compiles("${_gcp_cholmod_probe}" GCP_CHOLMOD_LINKS_ALONE_${_gcp_cholmod_key})
cmake_pop_check_state()

set(_gcp_cholmod_libs "${GCP_CHOLMOD_LIBRARY}" "${GCP_SUITESPARSECONFIG_LIBRARY}")

if(NOT GCP_CHOLMOD_LINKS_ALONE_${_gcp_cholmod_key})
  # Add what CHOLMOD itself depends on.
  set(_gcp_cholmod_deps)
  foreach(_lib IN ITEMS camd ccolamd colamd amd metis suitesparseconfig)
    # Debian's libmetis5 has no unversioned libmetis.so without libmetis-dev.
    find_library(GCP_SUITESPARSE_${_lib}_LIBRARY NAMES ${_lib} lib${_lib}.so.5)
    mark_as_advanced(GCP_SUITESPARSE_${_lib}_LIBRARY)
    if(GCP_SUITESPARSE_${_lib}_LIBRARY)
      list(APPEND _gcp_cholmod_deps "${GCP_SUITESPARSE_${_lib}_LIBRARY}")
    endif()
  endforeach()
  find_package(LAPACK QUIET)   # also looks for BLAS
  if(LAPACK_FOUND)
    list(APPEND _gcp_cholmod_deps ${LAPACK_LIBRARIES})
  endif()
  find_package(BLAS QUIET)
  if(BLAS_FOUND)
    list(APPEND _gcp_cholmod_deps ${BLAS_LIBRARIES})
  endif()
  find_package(Threads QUIET)
  if(Threads_FOUND)
    list(APPEND _gcp_cholmod_deps Threads::Threads)
  endif()
  find_library(GCP_LIBM_LIBRARY m)
  mark_as_advanced(GCP_LIBM_LIBRARY)
  if(GCP_LIBM_LIBRARY)
    list(APPEND _gcp_cholmod_deps "${GCP_LIBM_LIBRARY}")
  endif()
  # gfortran/gomp, needed by static reference LAPACK or by an OpenMP build.
  foreach(_lib IN ITEMS gfortran gomp)
    find_library(GCP_${_lib}_LIBRARY NAMES ${_lib} lib${_lib}.so.5 lib${_lib}.so.1)
    mark_as_advanced(GCP_${_lib}_LIBRARY)
    if(GCP_${_lib}_LIBRARY)
      list(APPEND _gcp_cholmod_deps "${GCP_${_lib}_LIBRARY}")
    endif()
  endforeach()

  cmake_push_check_state(RESET)
  set(CMAKE_REQUIRED_QUIET TRUE)
  set(CMAKE_REQUIRED_INCLUDES "${GCP_CHOLMOD_INCLUDE_DIR}")
  set(CMAKE_REQUIRED_LIBRARIES ${_gcp_cholmod_libs} ${_gcp_cholmod_deps})
  check_cxx_source_compiles("${_gcp_cholmod_probe}" GCP_CHOLMOD_LINKS_WITH_DEPS_${_gcp_cholmod_key})
  cmake_pop_check_state()

  if(NOT GCP_CHOLMOD_LINKS_WITH_DEPS_${_gcp_cholmod_key})
    if(NOT GCP_CHOLMOD_FIND_QUIETLY)
      message(STATUS "CHOLMOD: found ${GCP_CHOLMOD_LIBRARY} but a test program does not link; CHOLMOD disabled")
    endif()
    return()
  endif()
  list(APPEND _gcp_cholmod_libs ${_gcp_cholmod_deps})
endif()

# CHOLMOD runs some loops of its numeric factorization in OpenMP teams; the
# package runs them serially (see Cholmod_supernodal_llt) through the OpenMP
# runtime's API, linked without compiling anything with OpenMP. The runtime
# is the one the compiler's OpenMP support names (libgomp with GCC, the one
# Debian's CHOLMOD uses); if a program calling omp_set_max_active_levels()
# does not link, the loops keep CHOLMOD's teams.
# The GCP_HAS_ names are those of versions before 0.14, kept for one version.
set(_gcp_cholmod_definitions "CGAL_GCP_HAS_CHOLMOD=1" "GCP_HAS_CHOLMOD=1")
set(_gcp_cholmod_includes "${GCP_CHOLMOD_INCLUDE_DIR}")
find_package(OpenMP QUIET COMPONENTS CXX)
if(OpenMP_CXX_FOUND)
  string(MAKE_C_IDENTIFIER "${OpenMP_CXX_LIBRARIES}" _gcp_openmp_key)
  cmake_push_check_state(RESET)
  set(CMAKE_REQUIRED_QUIET TRUE)
  set(CMAKE_REQUIRED_INCLUDES ${OpenMP_CXX_INCLUDE_DIRS})
  set(CMAKE_REQUIRED_LIBRARIES ${OpenMP_CXX_LIBRARIES})
  check_cxx_source_compiles([=[
#include <omp.h>
int main()
{
  const int levels = omp_get_max_active_levels();
  omp_set_max_active_levels(0);
  omp_set_max_active_levels(levels);
  return 0;
}
]=] GCP_OPENMP_RUNTIME_LINKS_${_gcp_openmp_key})
  cmake_pop_check_state()
  if(GCP_OPENMP_RUNTIME_LINKS_${_gcp_openmp_key})
    list(APPEND _gcp_cholmod_libs ${OpenMP_CXX_LIBRARIES})
    list(APPEND _gcp_cholmod_includes ${OpenMP_CXX_INCLUDE_DIRS})
    list(APPEND _gcp_cholmod_definitions "CGAL_GCP_HAS_OPENMP_RUNTIME=1" "GCP_HAS_OPENMP_RUNTIME=1")
  endif()
  unset(_gcp_openmp_key)
endif()

# Cholmod_supernodal_llt looks up OpenBLAS's thread functions with dlsym().
list(APPEND _gcp_cholmod_libs ${CMAKE_DL_LIBS})

add_library(Global_conformal_parameterization::CHOLMOD INTERFACE IMPORTED)
set_target_properties(Global_conformal_parameterization::CHOLMOD PROPERTIES
  INTERFACE_INCLUDE_DIRECTORIES "${_gcp_cholmod_includes}"
  INTERFACE_LINK_LIBRARIES "${_gcp_cholmod_libs}"
  INTERFACE_COMPILE_DEFINITIONS "${_gcp_cholmod_definitions}")
set(GCP_CHOLMOD_FOUND TRUE)
set(GCP_CHOLMOD_LIBRARIES "${_gcp_cholmod_libs}")

unset(_gcp_cholmod_probe)
unset(_gcp_cholmod_key)
unset(_gcp_cholmod_libs)
unset(_gcp_cholmod_deps)
unset(_gcp_cholmod_definitions)
unset(_gcp_cholmod_includes)
