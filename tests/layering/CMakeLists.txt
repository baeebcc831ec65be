# The libraries' direction: drape_io may include the solver's public headers, the solver none of
# io's, and io nothing of the solver's private src/ (io/CMakeLists.txt). A breach fails
# `layering`; `layering_self_test` plants each kind of breach in a copy of the tree and checks
# that the script catches it.
add_test(NAME layering
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.sh ${PROJECT_SOURCE_DIR})
add_test(NAME layering_self_test
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.sh --self-test ${PROJECT_SOURCE_DIR})
