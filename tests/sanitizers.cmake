# Sanitizer builds (-DDRAPE_SANITIZE=...): what the GL tests need to run clean under
# AddressSanitizer. Included last from tests/CMakeLists.txt; scripts/test.sh sets the options.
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
