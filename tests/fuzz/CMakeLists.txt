# Fuzz targets (docs/SANITIZERS.md). Each target <name>.cpp defines LLVMFuzzerTestOneInput.
# Every build replays the seed corpus and the regression inputs as a test (replay_main.cpp);
# with -DDRAPE_FUZZ=ON (clang) the libFuzzer binaries are built too, and scripts/test.sh runs
# each for a fixed number of inputs.
set(DRAPE_FUZZ_DIR ${CMAKE_CURRENT_LIST_DIR})
function(drape_fuzz_target name)
  add_library(${name}_target OBJECT ${DRAPE_FUZZ_DIR}/${name}.cpp)
  target_link_libraries(${name}_target PUBLIC ${ARGN} drape_warnings)
  add_executable(${name}_replay ${DRAPE_FUZZ_DIR}/replay_main.cpp)
  target_link_libraries(${name}_replay PRIVATE ${name}_target)
  add_test(NAME fuzz.${name}.replay
    COMMAND ${name}_replay ${DRAPE_FUZZ_DIR}/corpus/${name} ${DRAPE_FUZZ_DIR}/regressions/${name})
  if(DRAPE_FUZZ)
    add_executable(${name} $<TARGET_OBJECTS:${name}_target>)
    target_link_libraries(${name} PRIVATE ${name}_target)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  endif()
endfunction()

drape_fuzz_target(fuzz_obj drape_io)
drape_fuzz_target(fuzz_cli drape_cli)
drape_fuzz_target(fuzz_scene drape_io)
