# The libraries' direction: drape_io may include the solver's public headers, the solver none of
# io's, and io nothing of the solver's private src/ (io/CMakeLists.txt). A breach fails
# `layering`; `layering_self_test` plants each kind of breach in a copy of the tree and checks
# that the script catches it.
add_test(NAME layering
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.sh ${PROJECT_SOURCE_DIR})
add_test(NAME layering_self_test
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.sh --self-test ${PROJECT_SOURCE_DIR})

# Functions that fit on a screen and files small enough to read whole (CONTRIBUTING.md,
# "Style"): `function_length` fails naming each function over 60 lines and each file over 400
# in solver/, app/, io/, python/ and bench/ (lizard, from PyPI, measures); `function_length_self_test` plants one
# of each, and ones exactly at the limits, in a copy and checks that only the long ones are caught.
find_package(Python3 COMPONENTS Interpreter)
add_test(NAME function_length
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_function_length.py ${PROJECT_SOURCE_DIR})
add_test(NAME function_length_self_test
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_function_length.py --self-test
          ${PROJECT_SOURCE_DIR})
