# The 'doc' target: the reference manual and user manual, with Doxygen.
# Any Doxygen warning fails the target (WARN_AS_ERROR in Doxyfile.in).

set(GCP_DOC_OUTPUT_DIR "${CMAKE_CURRENT_BINARY_DIR}")

# Formulas are rendered by MathJax: from Debian's libjs-mathjax when it is
# installed (readable offline), otherwise from Doxygen's default location.
if(EXISTS "/usr/share/javascript/mathjax/MathJax.js")
  set(GCP_DOC_MATHJAX_RELPATH "file:///usr/share/javascript/mathjax")
else()
  set(GCP_DOC_MATHJAX_RELPATH "https://cdn.jsdelivr.net/npm/mathjax@2")
endif()

configure_file(Doxyfile.in "${CMAKE_CURRENT_BINARY_DIR}/Doxyfile" @ONLY)

add_custom_target(doc
  COMMAND "${CMAKE_COMMAND}" -E remove_directory "${GCP_DOC_OUTPUT_DIR}/html"
  COMMAND Doxygen::doxygen "${CMAKE_CURRENT_BINARY_DIR}/Doxyfile"
  WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
  COMMENT "Generating the HTML documentation in ${GCP_DOC_OUTPUT_DIR}/html"
  VERBATIM)
