# Global_conformal_parameterization: a CGAL-style package, header-only or with
# its compiled core (the target Global_conformal_parameterization::Core).
cmake_minimum_required(VERSION 3.16)
# The version is that of include/CGAL/Global_conformal_parameterization/version.h.
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/include/CGAL/Global_conformal_parameterization/version.h" _gcp_version_line
     REGEX "#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_VERSION_STR ")
string(REGEX MATCH "[0-9]+\\.[0-9]+\\.[0-9]+" _gcp_version "${_gcp_version_line}")
project(Global_conformal_parameterization VERSION ${_gcp_version} LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

option(GCP_BUILD_TESTS "Build the Catch2 test suite" ON)
option(GCP_BUILD_EXAMPLES "Build the example executables (gcparam among them)" ON)
option(GCP_BUILD_BENCHMARKS "Build the benchmark executables" ON)
option(GCP_BUILD_DOC "Add the 'doc' target (needs Doxygen)" ON)
# Measured with GCC 12 on 2 cores: precompiling the CGAL/Eigen/Catch2 headers
# costs about 2.5 times parsing them (a 570 MB .gch), and saves about 3 s per
# test source; with 3 such sources it does not pay, hence OFF by default.
# The second build of scripts/test.sh: the tests and gcparam under
# AddressSanitizer and UndefinedBehaviorSanitizer (any report fails its test).
option(GCP_SANITIZE "Build with -fsanitize=address,undefined (scripts/test.sh's sanitizer stage)" OFF)
option(GCP_USE_PCH "Precompile the heavy CGAL/Eigen/Catch2 headers of the test executable" OFF)
# The Python module (python/) needs pybind11's CMake package (Debian's
# pybind11-dev) and is built for /usr/bin/python3, Debian's interpreter, whose
# NumPy it is tested with: a python3 first on PATH (pyenv's) has none. Not
# with the sanitizers: an instrumented module cannot load into the interpreter.
if(NOT DEFINED PYTHON_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter of the module global_conformal")
endif()
find_package(pybind11 CONFIG QUIET)
if(pybind11_FOUND AND NOT GCP_SANITIZE)
  set(_gcp_python_default ON)
else()
  set(_gcp_python_default OFF)
endif()
option(GCP_BUILD_PYTHON "Build the Python module global_conformal (ON when pybind11 is found)" ${_gcp_python_default})
if(GCP_BUILD_PYTHON AND NOT pybind11_FOUND)
  message(FATAL_ERROR "GCP_BUILD_PYTHON is ON but pybind11 was not found (install pybind11-dev)")
elseif(NOT pybind11_FOUND)
  message(STATUS "pybind11 not found: no Python module (install pybind11-dev)")
endif()

if(GCP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  # A sanitizer report exits with 86, which no test accepts (gcparam's
  # statuses are 0-3); the stack of an undefined behaviour is printed.
  set(GCP_SANITIZER_ENVIRONMENT "ASAN_OPTIONS=exitcode=86:detect_leaks=1:halt_on_error=1"
      "UBSAN_OPTIONS=exitcode=86:print_stacktrace=1:halt_on_error=1")
endif()
# Gives every test of the calling directory the sanitizers' options (called
# at the end of examples/ and test/).
function(gcp_set_sanitizer_environment)
  get_property(tests DIRECTORY PROPERTY TESTS)
  if(GCP_SANITIZE AND tests)
    set_tests_properties(${tests} PROPERTIES ENVIRONMENT "${GCP_SANITIZER_ENVIRONMENT}")
  endif()
endfunction()

# Dependencies, all from Debian packages.
find_package(CGAL REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.66 REQUIRED)
# Holomorphic_one_forms computes the topology on a second thread.
find_package(Threads REQUIRED)

# Optional sparse Cholesky solver (SuiteSparse CHOLMOD). Defines the target
# Global_conformal_parameterization::CHOLMOD, which carries CGAL_GCP_HAS_CHOLMOD=1.
include(GCPFindCHOLMOD)
option(GCP_WITH_CHOLMOD "Use SuiteSparse CHOLMOD in the tests, examples and benchmarks" ${GCP_CHOLMOD_FOUND})
if(GCP_WITH_CHOLMOD AND NOT GCP_CHOLMOD_FOUND)
  message(FATAL_ERROR "GCP_WITH_CHOLMOD is ON but CHOLMOD was not found (install libsuitesparse-dev, or pass -DGCP_WITH_CHOLMOD=OFF)")
endif()
if(GCP_WITH_CHOLMOD)
  message(STATUS "CHOLMOD: ${GCP_CHOLMOD_INCLUDE_DIR}, ${GCP_CHOLMOD_LIBRARIES}")
else()
  message(STATUS "CHOLMOD: not used")
endif()

# Optional algebraic multigrid solver (hypre with MPI), for
# Hypre_amg_solver_traits.h: the target Global_conformal_parameterization::HYPRE.
# Not in the sanitizer build: OpenMPI's own allocations would read as leaks.
include(GCPFindHYPRE)
if(GCP_SANITIZE)
  set(_gcp_hypre_default OFF)
else()
  set(_gcp_hypre_default ${GCP_HYPRE_FOUND})
endif()
option(GCP_WITH_HYPRE "Build gcparam's --solver amg and its tests with hypre" ${_gcp_hypre_default})
if(GCP_WITH_HYPRE AND NOT GCP_HYPRE_FOUND)
  message(FATAL_ERROR "GCP_WITH_HYPRE is ON but hypre with MPI was not found (install libhypre-dev, or pass -DGCP_WITH_HYPRE=OFF)")
endif()
message(STATUS "hypre (AMG solver): ${GCP_WITH_HYPRE}")
# The tests on two MPI ranks (FindMPI, called by GCPFindHYPRE, gives MPIEXEC_EXECUTABLE).
set(GCP_MPIEXEC_FLAGS)
if(GCP_WITH_HYPRE AND MPIEXEC_EXECUTABLE)
  execute_process(COMMAND ${MPIEXEC_EXECUTABLE} --version OUTPUT_VARIABLE _gcp_mpiexec_version ERROR_QUIET)
  if(_gcp_mpiexec_version MATCHES "Open MPI|OpenRTE")
    set(GCP_MPIEXEC_FLAGS --oversubscribe) # two ranks even on one core
  endif()
endif()

add_library(Global_conformal_parameterization INTERFACE)
add_library(Global_conformal_parameterization::Global_conformal_parameterization
            ALIAS Global_conformal_parameterization)
target_include_directories(Global_conformal_parameterization INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_compile_features(Global_conformal_parameterization INTERFACE cxx_std_17)
target_link_libraries(Global_conformal_parameterization INTERFACE CGAL::CGAL Eigen3::Eigen Threads::Threads)
# Inside this build tree every consumer (tests, examples, benchmarks) gets
# CHOLMOD and CGAL_GCP_HAS_CHOLMOD=1 when enabled. The installed target does not
# force it on users: they link Global_conformal_parameterization::CHOLMOD.
if(GCP_WITH_CHOLMOD)
  target_link_libraries(Global_conformal_parameterization INTERFACE
    $<BUILD_INTERFACE:Global_conformal_parameterization::CHOLMOD>)
endif()

# The compiled core (include/.../internal/library_mode.h): the non-template
# functions of the pipeline compiled once, so that the headers only declare
# them for the programs that link it (CGAL_GCP_COMPILED_LIBRARY). A static
# library with position-independent code, so that shared objects (the Python
# module) can link it too. The tests, gcparam and the Python module link
# it; the other examples and the benchmarks build header-only, so both ways
# are built and run by ctest.
add_library(Global_conformal_parameterization_core STATIC
  src/topology.cpp
  src/holomorphic_forms.cpp
  src/branched_maps.cpp
  src/genus_zero.cpp)
add_library(Global_conformal_parameterization::Core ALIAS Global_conformal_parameterization_core)
set_target_properties(Global_conformal_parameterization_core PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  EXPORT_NAME Core
  OUTPUT_NAME CGAL_global_conformal_parameterization)
target_compile_definitions(Global_conformal_parameterization_core PUBLIC CGAL_GCP_COMPILED_LIBRARY)
target_link_libraries(Global_conformal_parameterization_core PUBLIC Global_conformal_parameterization)

# Installation: headers, exported targets, package configuration.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(GCP_INSTALL_CMAKEDIR "${CMAKE_INSTALL_DATADIR}/cmake/Global_conformal_parameterization"
    CACHE STRING "Where to install the CMake package configuration (relative to the prefix)")
mark_as_advanced(GCP_INSTALL_CMAKEDIR)

install(TARGETS Global_conformal_parameterization Global_conformal_parameterization_core
        EXPORT Global_conformal_parameterizationTargets
        ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}")
install(DIRECTORY include/ DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}"
        FILES_MATCHING PATTERN "*.h")
install(EXPORT Global_conformal_parameterizationTargets
        NAMESPACE Global_conformal_parameterization::
        DESTINATION "${GCP_INSTALL_CMAKEDIR}")
configure_package_config_file(
  cmake/Global_conformal_parameterizationConfig.cmake.in
  "${CMAKE_CURRENT_BINARY_DIR}/Global_conformal_parameterizationConfig.cmake"
  INSTALL_DESTINATION "${GCP_INSTALL_CMAKEDIR}")
write_basic_package_version_file(
  "${CMAKE_CURRENT_BINARY_DIR}/Global_conformal_parameterizationConfigVersion.cmake"
  VERSION ${PROJECT_VERSION}
  COMPATIBILITY SameMinorVersion
  ARCH_INDEPENDENT)
install(FILES
  "${CMAKE_CURRENT_BINARY_DIR}/Global_conformal_parameterizationConfig.cmake"
  "${CMAKE_CURRENT_BINARY_DIR}/Global_conformal_parameterizationConfigVersion.cmake"
  cmake/GCPFindCHOLMOD.cmake
  cmake/GCPFindHYPRE.cmake
  DESTINATION "${GCP_INSTALL_CMAKEDIR}")

# The data folder, for tests and examples.
set(GCP_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")
# The public meshes shared by the project's sessions; tests that read them
# skip cleanly when the folder is absent.
set(GCP_SHARED_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared/data" CACHE PATH
    "Folder of public test meshes (real/, meshes/), read by some tests when present")

if(GCP_BUILD_TESTS OR GCP_BUILD_EXAMPLES OR GCP_BUILD_PYTHON)
  enable_testing()
endif()
if(GCP_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(GCP_BUILD_TESTS)
  add_subdirectory(test)
endif()
if(GCP_BUILD_BENCHMARKS)
  add_subdirectory(benchmark)
endif()
# After examples/: the Python tests run gcparam when it is built.
if(GCP_BUILD_PYTHON)
  add_subdirectory(python)
endif()

# Reference manual: the 'doc' target (Doxygen warnings are errors).
if(GCP_BUILD_DOC)
  find_package(Doxygen)
  if(DOXYGEN_FOUND)
    add_subdirectory(doc)
  else()
    message(STATUS "Doxygen not found: no 'doc' target")
  endif()
endif()
