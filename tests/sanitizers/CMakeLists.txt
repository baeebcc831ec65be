# Sanitizer builds (-DDRAPE_SANITIZE=..., scripts/sanitize.sh): canaries that prove each
# sanitizer still reports (what the GL tests need under AddressSanitizer is mesa_preload.cmake).
if(NOT DRAPE_SANITIZE)
  return()
endif()
add_executable(sanitizer_canary ${CMAKE_CURRENT_SOURCE_DIR}/canary.cpp)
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

