# Sanitizer builds (-DDRAPE_SANITIZE=..., scripts/sanitize.sh): canaries that prove each
# sanitizer still reports, and what the GL tests need under AddressSanitizer. Included last
# from tests/CMakeLists.txt.
if(NOT DRAPE_SANITIZE)
  return()
endif()
add_executable(sanitizer_canary ${CMAKE_CURRENT_SOURCE_DIR}/sanitizers/canary.cpp)
target_link_libraries(sanitizer_canary PRIVATE OpenMP::OpenMP_CXX)
add_custom_target(sanitizer_canaries DEPENDS sanitizer_canary)
function(drape_canary mode expected)
  add_test(NAME sanitizer.${mode} COMMAND sanitizer_canary ${mode})
  set_tests_properties(sanitizer.${mode} PROPERTIES PASS_REGULAR_EXPRESSION "${expected}")
endfunction()
if(DRAPE_SANITIZE MATCHES "address")
  drape_canary(heap "AddressSanitizer: heap-buffer-overflow")
  drape_canary(leak "LeakSanitizer: detected memory leaks")  # lsan.supp must not hide it
endif()
if(DRAPE_SANITIZE MATCHES "undefined")
  drape_canary(ubsan "runtime error: signed integer overflow")
endif()
if(DRAPE_SANITIZE MATCHES "thread")
  drape_canary(race "ThreadSanitizer: data race")
  add_test(NAME sanitizer.clean-omp COMMAND sanitizer_canary clean-omp)  # no false report
  set_tests_properties(sanitizer.clean-omp PROPERTIES FAIL_REGULAR_EXPRESSION "ThreadSanitizer")
endif()

if(NOT DRAPE_SANITIZE MATCHES "address")
  return()
endif()
# Through GLX, Mesa dlopens its DRI driver and closes it before exit, so LeakSanitizer meets
# the driver's leaks with no module to name (tests/sanitizers/lsan.supp cannot match them).
# Preloading the driver keeps it mapped: what it still holds is then reachable, not leaked.
find_file(DRAPE_MESA_DRI_DRIVER swrast_dri.so
  PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/dri /usr/lib/dri /usr/lib64/dri NO_DEFAULT_PATH)
if(NOT DRAPE_MESA_DRI_DRIVER)
  message(WARNING "drape: Mesa's swrast_dri.so not found; viewer tests may report Mesa leaks")
  return()
endif()
get_property(_drape_tests DIRECTORY PROPERTY TESTS)
foreach(_t IN LISTS _drape_tests)
  get_test_property(${_t} LABELS _labels)
  if("viewer" IN_LIST _labels OR _t STREQUAL "shot.smoke_view")
    set_property(TEST ${_t} APPEND PROPERTY ENVIRONMENT LD_PRELOAD=${DRAPE_MESA_DRI_DRIVER})
  endif()
endforeach()
