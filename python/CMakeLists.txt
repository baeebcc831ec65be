# The Python package `drape`: the extension drape._core (nanobind; src/), the pure-Python part
# (drape/: __init__, sweep) and the type stubs, laid out together in the build tree
# (build/python/drape), where the tests import it. `pip install .` (pyproject.toml,
# scikit-build-core) builds this folder's targets and installs the same files.
find_package(nanobind CONFIG REQUIRED HINTS "${_drape_nanobind_dir}")

set(DRAPE_PY_OUT ${CMAKE_CURRENT_BINARY_DIR}/drape)
nanobind_add_module(_core NB_STATIC
  src/module.cpp
  src/py_json.cpp
  src/py_scene.cpp
  src/py_simulation.cpp
  src/py_state.cpp
  src/py_params.cpp
  src/py_render.cpp
)
set_target_properties(_core PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${DRAPE_PY_OUT})
target_link_libraries(_core PRIVATE drape_io drape_solver drape_warnings)
# nanobind's and Python's headers as system headers: our warnings are for our code.
target_include_directories(_core SYSTEM PRIVATE ${NB_DIR}/include ${Python_INCLUDE_DIRS})
if(DRAPE_VIEWER)
  # render(): the viewer's still through OSMesa, as `drape shot` draws it.
  target_link_libraries(_core PRIVATE drape_viewer drape_platform_osmesa)
  target_compile_definitions(_core PRIVATE DRAPE_HAS_VIEWER=1)
endif()

# The pure-Python files beside the extension.
file(GLOB DRAPE_PY_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/drape/*.py ${CMAKE_CURRENT_SOURCE_DIR}/drape/py.typed)
set(_drape_py_copies)
foreach(_f IN LISTS DRAPE_PY_FILES)
  get_filename_component(_n ${_f} NAME)
  add_custom_command(OUTPUT ${DRAPE_PY_OUT}/${_n}
    COMMAND ${CMAKE_COMMAND} -E copy ${_f} ${DRAPE_PY_OUT}/${_n}
    DEPENDS ${_f} VERBATIM)
  list(APPEND _drape_py_copies ${DRAPE_PY_OUT}/${_n})
endforeach()
add_custom_target(drape_python_files ALL DEPENDS ${_drape_py_copies})

# Type stubs of the extension (nanobind's stubgen imports the built package).
nanobind_add_stub(drape_core_stub
  MODULE drape._core
  OUTPUT ${DRAPE_PY_OUT}/_core.pyi
  PYTHON_PATH ${CMAKE_CURRENT_BINARY_DIR}
  DEPENDS _core drape_python_files)

install(TARGETS _core LIBRARY DESTINATION drape COMPONENT python)
install(FILES ${DRAPE_PY_OUT}/_core.pyi DESTINATION drape COMPONENT python)

if(DRAPE_TESTS)
  # pytest on the build tree's package, one ctest per file (ctest -j runs them side by side),
  # from the source root as a user would run the README's example.
  set(_drape_py_env
    PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR}
    DRAPE_BIN=$<TARGET_FILE:drape>
    GALLIUM_DRIVER=llvmpipe MESA_SHADER_CACHE_DISABLE=true LP_NUM_THREADS=2 OMP_WAIT_POLICY=passive)
  if(TARGET drape_image_tool)
    list(APPEND _drape_py_env IMAGE_TOOL=$<TARGET_FILE:drape_image_tool>)
  endif()
  file(GLOB _drape_py_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(_t IN LISTS _drape_py_tests)
    get_filename_component(_n ${_t} NAME_WE)
    string(REGEX REPLACE "^test_" "" _n ${_n})
    add_test(NAME python.${_n}
      COMMAND ${CMAKE_COMMAND} -E env ${_drape_py_env}
              ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${_t}
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(python.${_n} PROPERTIES LABELS python TIMEOUT 300)
  endforeach()
  # The sweep starts a Ray cluster and needs Ray, which only scripts/setup.sh --ray installs: a
  # long test (scripts/test_long.sh), which without Ray would skip.
  set_tests_properties(python.sweep PROPERTIES LABELS "python;long")
endif()
