# The Python module global_conformal (issue 26): one translation unit, linked
# with the package's compiled core (and CHOLMOD when the build uses it).
# NO_EXTRAS: no link-time optimization, which would compile the one large
# translation unit a second time at link (the other targets have none either).
pybind11_add_module(global_conformal NO_EXTRAS global_conformal.cpp)
target_link_libraries(global_conformal PRIVATE Global_conformal_parameterization::Core)

# Installed into the prefix's site directory of the interpreter it was built
# for: PREFIX/lib/python3.X/site-packages (add it to PYTHONPATH when the
# prefix is not the interpreter's own).
set(GCP_PYTHON_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/python${PYTHON_VERSION_MAJOR}.${PYTHON_VERSION_MINOR}/site-packages"
    CACHE STRING "Where to install the Python module (relative to the prefix)")
mark_as_advanced(GCP_PYTHON_INSTALL_DIR)
install(TARGETS global_conformal LIBRARY DESTINATION "${GCP_PYTHON_INSTALL_DIR}")

# The pytest suite and the example script, run on the module of the build
# tree; the suite compares the period matrices with gcparam's reports, so it
# is given gcparam when the examples are built.
execute_process(COMMAND "${PYTHON_EXECUTABLE}" -c "import numpy, pytest"
                RESULT_VARIABLE _gcp_python_test_modules OUTPUT_QUIET ERROR_QUIET)
if(NOT _gcp_python_test_modules EQUAL 0)
  message(STATUS "Python tests not added: ${PYTHON_EXECUTABLE} cannot import numpy and pytest "
                 "(install python3-numpy and python3-pytest)")
  return()
endif()
set(_gcp_python_environment "PYTHONPATH=$<TARGET_FILE_DIR:global_conformal>" "GCP_DATA_DIR=${GCP_DATA_DIR}")
if(TARGET gcparam)
  list(APPEND _gcp_python_environment "GCP_GCPARAM=$<TARGET_FILE:gcparam>")
endif()
add_test(NAME python_module
         COMMAND "${PYTHON_EXECUTABLE}" -m pytest -q -p no:cacheprovider "${CMAKE_CURRENT_SOURCE_DIR}/tests")
add_test(NAME python_example_map_mesh
         COMMAND "${PYTHON_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/examples/python/map_mesh.py"
                 "${GCP_DATA_DIR}/eight.off" "${CMAKE_CURRENT_BINARY_DIR}/eight_map.png")
set_tests_properties(python_module python_example_map_mesh PROPERTIES ENVIRONMENT "${_gcp_python_environment}")
