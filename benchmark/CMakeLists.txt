# gcp_benchmark: timings, floor, CGAL DCM / LSCM comparison and peak RSS of the
# whole pipeline (see scripts/benchmark.sh). Not registered with ctest.

# CGAL's Surface_mesh_parameterization needs CGAL_EIGEN3_ENABLED for its
# default (Eigen) solvers: CGAL::Eigen3_support carries it.
include(CGAL_Eigen3_support)

add_executable(gcp_benchmark gcp_benchmark.cpp)
target_link_libraries(gcp_benchmark PRIVATE Global_conformal_parameterization)
if(TARGET CGAL::Eigen3_support)
  target_link_libraries(gcp_benchmark PRIVATE CGAL::Eigen3_support)
else()
  target_compile_definitions(gcp_benchmark PRIVATE CGAL_EIGEN3_ENABLED)
endif()
target_compile_definitions(gcp_benchmark PRIVATE GCP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Measured at -O2 whatever the build type's flags (-g1: the line tables perf needs,
# no effect on the code, and a faster compile than -g).
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(gcp_benchmark PRIVATE $<$<CONFIG:Release>:-O2 -g1>)
endif()

# gcp_genus_zero_benchmark: conformal_map_to_sphere() / conformal_map_to_disk()
# on genus-0 mesh files against CGAL's parameterizers, and the sphere map of
# 100k-1M-face icospheres against one CHOLMOD factorization (see
# scripts/genus_zero_benchmark.sh). Not registered with ctest.
add_executable(gcp_genus_zero_benchmark genus_zero_benchmark.cpp)
target_link_libraries(gcp_genus_zero_benchmark PRIVATE Global_conformal_parameterization)
if(TARGET CGAL::Eigen3_support)
  target_link_libraries(gcp_genus_zero_benchmark PRIVATE CGAL::Eigen3_support)
else()
  target_compile_definitions(gcp_genus_zero_benchmark PRIVATE CGAL_EIGEN3_ENABLED)
endif()
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(gcp_genus_zero_benchmark PRIVATE $<$<CONFIG:Release>:-O2 -g1>)
endif()
