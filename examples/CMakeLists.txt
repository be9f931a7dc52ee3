find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PNG REQUIRED)

add_executable(gcparam gcparam.cpp)
target_link_libraries(gcparam PRIVATE Global_conformal_parameterization CLI11::CLI11 nlohmann_json::nlohmann_json
                      PNG::PNG)

add_executable(period_matrix period_matrix.cpp)
target_link_libraries(period_matrix PRIVATE Global_conformal_parameterization)
target_compile_definitions(period_matrix PRIVATE GCP_DATA_DIR="${GCP_DATA_DIR}")

# Every example runs on a bundled mesh.
add_test(NAME example_gcparam_genus2
         COMMAND gcparam "${GCP_DATA_DIR}/eight.off" --report "${CMAKE_CURRENT_BINARY_DIR}/eight.json"
                 --uv "${CMAKE_CURRENT_BINARY_DIR}/eight_uv.obj")
add_test(NAME example_gcparam_torus
         COMMAND gcparam "${GCP_DATA_DIR}/torus.obj" --report "${CMAKE_CURRENT_BINARY_DIR}/torus.json" --solver ldlt)
add_test(NAME example_gcparam_bordered
         COMMAND gcparam "${GCP_DATA_DIR}/chipped-torus.obj" --report "${CMAKE_CURRENT_BINARY_DIR}/chipped.json")
add_test(NAME example_gcparam_sphere
         COMMAND gcparam "${GCP_DATA_DIR}/spot.obj" --report "${CMAKE_CURRENT_BINARY_DIR}/spot.json"
                 --uv "${CMAKE_CURRENT_BINARY_DIR}/spot_sphere.off")
add_test(NAME example_gcparam_disk
         COMMAND gcparam "${GCP_DATA_DIR}/face.obj" --report "${CMAKE_CURRENT_BINARY_DIR}/face.json")
add_test(NAME example_gcparam_atlas_genus2
         COMMAND gcparam "${GCP_DATA_DIR}/double-torus.obj" --report "${CMAKE_CURRENT_BINARY_DIR}/double-torus.json"
                 --geometry-image 32 "${CMAKE_CURRENT_BINARY_DIR}/double-torus")
add_test(NAME example_gcparam_auto_holes
         COMMAND gcparam "${GCP_DATA_DIR}/spot.obj" --auto-holes 3 --report "${CMAKE_CURRENT_BINARY_DIR}/spot_holes.json")
# Invalid input: a clear message and a non-zero exit.
add_test(NAME example_gcparam_rejects_non_manifold COMMAND gcparam "${GCP_DATA_DIR}/fan3.obj")
set_tests_properties(example_gcparam_rejects_non_manifold PROPERTIES WILL_FAIL TRUE)
add_test(NAME example_period_matrix COMMAND period_matrix)
