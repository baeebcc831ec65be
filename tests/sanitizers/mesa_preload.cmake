# Under AddressSanitizer (-DDRAPE_SANITIZE=address...): through GLX, Mesa dlopens its DRI driver
# and closes it before exit, so LeakSanitizer meets the driver's leaks with no module to name
# (lsan.supp cannot match them). Preloading the driver keeps it mapped: what it still holds is
# then reachable, not leaked. DRAPE_MESA_PRELOAD is the driver to preload (empty otherwise);
# drape_preload_mesa(test...) gives it to tests of the calling folder that open a GL window.
set(DRAPE_MESA_PRELOAD "")
if(DRAPE_SANITIZE MATCHES "address")
  find_file(DRAPE_MESA_DRI_DRIVER swrast_dri.so
    PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/dri /usr/lib/dri /usr/lib64/dri NO_DEFAULT_PATH)
  if(DRAPE_MESA_DRI_DRIVER)
    set(DRAPE_MESA_PRELOAD ${DRAPE_MESA_DRI_DRIVER})
  else()
    message(WARNING "drape: Mesa's swrast_dri.so not found; viewer tests may report Mesa leaks")
  endif()
endif()

function(drape_preload_mesa)
  if(DRAPE_MESA_PRELOAD)
    foreach(_t IN LISTS ARGN)
      set_property(TEST ${_t} APPEND PROPERTY ENVIRONMENT LD_PRELOAD=${DRAPE_MESA_PRELOAD})
    endforeach()
  endif()
endfunction()
