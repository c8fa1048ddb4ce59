# Every public function (GRN_API in include/granular/*.h) must appear in the
# API reference docs/api.md as `name(`.
add_test(NAME api_docs_coverage
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_api_docs.sh ${PROJECT_SOURCE_DIR})

# The layers on top of the simulation core (probes that observe, the peak
# search, measurements, builders, launches) include no header of the core's
# state: they use the public API, as a user's code would.
add_test(NAME layers_public_api
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_layers.sh ${PROJECT_SOURCE_DIR})
