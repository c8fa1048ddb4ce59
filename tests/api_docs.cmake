# Every public function (GRN_API in include/granular/*.h) must appear in the
# API reference docs/api.md as `name(`.
add_test(NAME api_docs_coverage
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_api_docs.sh ${PROJECT_SOURCE_DIR})
