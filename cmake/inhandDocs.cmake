# The API reference: Doxygen over every header under include/inhand, with
# docs/README.md as the main page. Target inhand_docs; output in
# <build>/docs/api/html/index.html. Any Doxygen warning (an undocumented public
# symbol, a wrong @param) fails the target; implementation details in the
# namespaces detail/internal need no documentation.
find_package(Doxygen QUIET)
if(DOXYGEN_FOUND AND INHAND_TOP_LEVEL)
  set(_inhand_docs_default ON)
else()
  set(_inhand_docs_default OFF)
endif()
option(INHAND_BUILD_DOCS "Add the inhand_docs target (Doxygen API reference)" ${_inhand_docs_default})

if(INHAND_BUILD_DOCS)
  if(NOT DOXYGEN_FOUND)
    message(FATAL_ERROR "INHAND_BUILD_DOCS is ON but Doxygen was not found (Debian: apt-get install doxygen)")
  endif()
  set(INHAND_DOCS_OUTPUT_DIR ${PROJECT_BINARY_DIR}/docs/api)
  configure_file(${PROJECT_SOURCE_DIR}/docs/Doxyfile.in ${PROJECT_BINARY_DIR}/docs/Doxyfile @ONLY)
  add_custom_target(inhand_docs
    COMMAND ${CMAKE_COMMAND} -E make_directory ${INHAND_DOCS_OUTPUT_DIR}
    COMMAND Doxygen::doxygen ${PROJECT_BINARY_DIR}/docs/Doxyfile
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    COMMENT "Doxygen: API reference in ${INHAND_DOCS_OUTPUT_DIR}/html/index.html"
    VERBATIM)
  # CI runs the reference build (and so its warnings-as-errors) with the tests.
  if(INHAND_BUILD_TESTS)
    add_test(NAME docs.doxygen
      COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target inhand_docs)
    set_tests_properties(docs.doxygen PROPERTIES LABELS docs TIMEOUT 600)
  endif()
endif()
