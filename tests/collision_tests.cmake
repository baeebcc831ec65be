# Self-collision and collider tests, and the study behind docs/BENCHMARKS.md (## Self-collision).
# Included from tests/CMakeLists.txt after find_package(GTest) and include(GoogleTest).
add_executable(drape_collision_tests
  ${CMAKE_CURRENT_LIST_DIR}/test_self_collision.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_colliders.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_collider_winding.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_contact_energy.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_scene_shapes.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_moving_colliders.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_scene_colliders.cpp)
target_compile_definitions(drape_collision_tests PRIVATE
  DRAPE_COLLIDER_DIR="${CMAKE_CURRENT_LIST_DIR}/../assets/colliders")
target_link_libraries(drape_collision_tests PRIVATE drape_oracle drape_io GTest::gtest_main drape_warnings)
# Some tests check the contact stage itself (when lists are rebuilt), an internal header.
target_include_directories(drape_collision_tests PRIVATE ${PROJECT_SOURCE_DIR}/solver/src)
gtest_discover_tests(drape_collision_tests DISCOVERY_TIMEOUT 60)

# Not a test: interpenetration off vs on, hash cost per substep, SDF vs exact queries. It
# times the CPU contact stage directly, so it sees the solver's internal headers.
add_executable(drape_collision_study ${CMAKE_CURRENT_LIST_DIR}/collision_study.cpp)
target_include_directories(drape_collision_study PRIVATE ${PROJECT_SOURCE_DIR}/solver/src)
target_link_libraries(drape_collision_study PRIVATE drape_io drape_warnings)

# The committed collider meshes are byte for byte what scripts/gen_colliders.py makes.
find_program(DRAPE_COLLIDER_PYTHON NAMES python3 python)
if(DRAPE_COLLIDER_PYTHON)
  add_test(NAME collider_assets_reproducible
    COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/collider_assets_test.sh ${DRAPE_COLLIDER_PYTHON} ${CMAKE_CURRENT_LIST_DIR}/..)
endif()
