# Few translation units on purpose: CGAL and Catch2 compile slowly.
find_package(Catch2 2 REQUIRED)
find_package(PNG REQUIRED)

add_executable(gcp_tests
  test_main.cpp
  test_validation.cpp
  test_input.cpp
  test_generators.cpp
  test_topology.cpp
  test_forms.cpp
  test_genus_zero.cpp
  test_atlas.cpp
  test_pictures.cpp)
target_link_libraries(gcp_tests PRIVATE Global_conformal_parameterization::Core Catch2::Catch2 PNG::PNG)
target_compile_definitions(gcp_tests PRIVATE GCP_DATA_DIR="${GCP_DATA_DIR}" GCP_SHARED_DATA_DIR="${GCP_SHARED_DATA_DIR}")

add_test(NAME unit_tests COMMAND gcp_tests)

# Precompiled heavy headers (GCP_USE_PCH). test_main.cpp is left out: it must
# see CATCH_CONFIG_MAIN before <catch2/catch.hpp>.
if(GCP_USE_PCH)
  target_precompile_headers(gcp_tests PRIVATE
    <CGAL/Exact_predicates_inexact_constructions_kernel.h>
    <CGAL/Surface_mesh.h>
    <CGAL/Polyhedron_3.h>
    <Eigen/Sparse>
    <catch2/catch.hpp>)
  set_source_files_properties(test_main.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
endif()

# Install this build tree into a scratch prefix and build test/downstream
# against it (find_package + the exported target); not in the sanitizer
# build, which builds only the tests and gcparam.
if(NOT GCP_SANITIZE)
  add_test(NAME downstream_install
    COMMAND "${CMAKE_COMMAND}"
            "-DGCP_BUILD_DIR=${PROJECT_BINARY_DIR}"
            "-DGCP_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
            "-DGCP_WORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/downstream"
            "-DGCP_CONFIG=$<CONFIG>"
            "-DGCP_CXX_COMPILER=${CMAKE_CXX_COMPILER}"
            "-DGCP_GENERATOR=${CMAKE_GENERATOR}"
            -P "${PROJECT_SOURCE_DIR}/cmake/GCPDownstreamTest.cmake")
  set_tests_properties(downstream_install PROPERTIES TIMEOUT 600)
endif()

gcp_set_sanitizer_environment()

# The AMG solver (hypre) against the direct one on closed and bordered meshes
# of genus 1 to 4; reported as skipped where hypre or MPI is missing.
if(GCP_WITH_HYPRE)
  add_executable(gcp_amg_agreement amg/agreement.cpp)
  target_link_libraries(gcp_amg_agreement PRIVATE Global_conformal_parameterization::Core
                        Global_conformal_parameterization::HYPRE)
  set(_gcp_amg_meshes "${GCP_DATA_DIR}/eight.off" "${GCP_DATA_DIR}/double-torus.obj" "${GCP_DATA_DIR}/kitten.off"
                      "${GCP_DATA_DIR}/chipped-torus.obj" "${GCP_DATA_DIR}/eight-hole.off")
  if(EXISTS "${GCP_SHARED_DATA_DIR}/meshes/fertility.off")
    list(APPEND _gcp_amg_meshes "${GCP_SHARED_DATA_DIR}/meshes/fertility.off")
  endif()
  add_test(NAME amg_agrees_with_direct_solver COMMAND gcp_amg_agreement ${_gcp_amg_meshes})
  # Hypre_amg_settings reach hypre: the strength of 3D problems, other iterations, the same agreement.
  add_test(NAME amg_strength_0_5_agrees_with_direct_solver
           COMMAND gcp_amg_agreement --strong-threshold 0.5 ${_gcp_amg_meshes})
  # The same with the solves distributed over two MPI ranks, on a 10k-face
  # torus and the data meshes; skipped, with a message, where no mpiexec was found.
  if(MPIEXEC_EXECUTABLE)
    add_test(NAME amg_on_two_ranks_agrees_with_direct_solver
             COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 ${GCP_MPIEXEC_FLAGS} $<TARGET_FILE:gcp_amg_agreement>
                     --torus 50 100 ${_gcp_amg_meshes})
    # Open MPI refuses to start as root (CI containers) unless told.
    set_tests_properties(amg_on_two_ranks_agrees_with_direct_solver PROPERTIES
                         ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1" TIMEOUT 600)
  else()
    add_test(NAME amg_on_two_ranks_agrees_with_direct_solver
             COMMAND sh -c "echo 'no mpiexec found: the two-rank AMG test is skipped'; exit 77")
    set_tests_properties(amg_on_two_ranks_agrees_with_direct_solver PROPERTIES SKIP_RETURN_CODE 77)
  endif()
elseif(NOT GCP_SANITIZE)
  add_test(NAME amg_agrees_with_direct_solver
           COMMAND sh -c "echo 'hypre or MPI not found (libhypre-dev): the AMG solver is not built, this test is skipped'; exit 77")
  set_tests_properties(amg_agrees_with_direct_solver PROPERTIES SKIP_RETURN_CODE 77)
endif()
