# The API reference (target `docs`): Doxygen over the public headers and docs/*.md, into
# <build>/docs/html. Not part of `all`; tools/check/docs.sh builds it in CI with warnings as
# errors and checks the result in a browser. ORIENT_DOCS_WARN_AS_ERROR=NO lets a local build show
# every warning instead of stopping at the first.
find_package(Doxygen QUIET)
set(ORIENT_DOCS_WARN_AS_ERROR "FAIL_ON_WARNINGS" CACHE STRING
    "Doxygen WARN_AS_ERROR for the docs target (NO, YES or FAIL_ON_WARNINGS)")
if(DOXYGEN_FOUND)
  set(ORIENT_DOCS_OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/docs)
  file(GLOB orient_doc_pages LIST_DIRECTORIES false ${PROJECT_SOURCE_DIR}/docs/*.md)
  list(SORT orient_doc_pages)
  list(REMOVE_ITEM orient_doc_pages ${PROJECT_SOURCE_DIR}/docs/conventions.md)
  list(JOIN orient_doc_pages " \\\n                         " ORIENT_DOCS_PAGES)
  configure_file(${PROJECT_SOURCE_DIR}/docs/api/Doxyfile.in ${ORIENT_DOCS_OUTPUT}/Doxyfile @ONLY)
  add_custom_target(docs
    COMMAND ${CMAKE_COMMAND} -E remove_directory ${ORIENT_DOCS_OUTPUT}/html
    COMMAND ${DOXYGEN_EXECUTABLE} ${ORIENT_DOCS_OUTPUT}/Doxyfile
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    COMMENT "API reference: ${ORIENT_DOCS_OUTPUT}/html/index.html"
    VERBATIM)
endif()
