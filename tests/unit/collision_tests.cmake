# Self-collision and collider tests (the study behind docs/BENCHMARKS.md, ## Self-collision, is
# in bench/). Included from tests/unit/CMakeLists.txt.
add_executable(drape_collision_tests
  ${CMAKE_CURRENT_LIST_DIR}/test_self_collision.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_colliders.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_collider_winding.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_contact_energy.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_scene_shapes.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_moving_colliders.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_scene_colliders.cpp)
target_compile_definitions(drape_collision_tests PRIVATE
  DRAPE_COLLIDER_DIR="${PROJECT_SOURCE_DIR}/assets/colliders")
target_link_libraries(drape_collision_tests PRIVATE drape_oracle drape_io GTest::gtest_main drape_warnings)
# Some tests check the contact stage itself (when lists are rebuilt), an internal header.
target_include_directories(drape_collision_tests PRIVATE ${PROJECT_SOURCE_DIR}/solver/src)
gtest_discover_tests(drape_collision_tests DISCOVERY_TIMEOUT 60)
