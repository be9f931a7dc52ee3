# A project that uses an installed Global_conformal_parameterization, as a
# user would. Run by the ctest test 'downstream_install'
# (cmake/GCPDownstreamTest.cmake).
cmake_minimum_required(VERSION 3.16)
project(gcp_downstream LANGUAGES CXX)

# The version asked for is checked against the installed package's (the
# version header's); main.cpp checks the header's macros.
find_package(Global_conformal_parameterization 0.14 REQUIRED)

add_executable(app main.cpp)
target_link_libraries(app PRIVATE Global_conformal_parameterization::Global_conformal_parameterization)
target_compile_definitions(app PRIVATE PACKAGE_VERSION="${Global_conformal_parameterization_VERSION}")

# A user's program of the whole pipeline (client.cpp says what it checks),
# with the installed compiled core (app is header-only).
add_executable(client client.cpp)
target_link_libraries(client PRIVATE Global_conformal_parameterization::Core)

# The optional solver target, when the installed package found CHOLMOD here.
if(TARGET Global_conformal_parameterization::CHOLMOD)
  target_link_libraries(app PRIVATE Global_conformal_parameterization::CHOLMOD)
  target_link_libraries(client PRIVATE Global_conformal_parameterization::CHOLMOD)
endif()
