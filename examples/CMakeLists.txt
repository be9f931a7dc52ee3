find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_executable(gcparam gcparam.cpp)
target_link_libraries(gcparam PRIVATE Global_conformal_parameterization CLI11::CLI11 nlohmann_json::nlohmann_json)

add_test(NAME example_gcparam_genus2
         COMMAND gcparam "${GCP_DATA_DIR}/eight.off" --report "${CMAKE_CURRENT_BINARY_DIR}/eight.json")
