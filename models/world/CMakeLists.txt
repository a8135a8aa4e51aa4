# The simulated world (arm, camera, renderer, targets) in its own target. The controller
# (graspkit::control) must never link it: the thesis's controller knows neither the kinematic
# model nor the camera (ch. 3 §3.1), only the joint limits. The CLI, the tests and the benchmarks
# link world + control and wire the robot interface (graspkit/world/servo_robot.hpp).
file(GLOB_RECURSE world_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(graspkit_world STATIC ${world_srcs})
target_include_directories(graspkit_world PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(graspkit_world PUBLIC graspkit::models Eigen3::Eigen opencv_core PRIVATE graspkit_warnings)
add_library(graspkit::world ALIAS graspkit_world)

# The glue between the world and the controller: the simulated robot behind control's Robot
# interface, the thesis's tasks and experiments, and RunPositioning (the demo's entry point).
# It links both; graspkit::control itself links neither this nor graspkit::world.
file(GLOB_RECURSE servo_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/servo/src/*.cpp)
add_library(graspkit_world_servo STATIC ${servo_srcs})
target_include_directories(graspkit_world_servo PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/servo/include)
target_link_libraries(graspkit_world_servo PUBLIC graspkit::world graspkit::control TBB::tbb PRIVATE graspkit_warnings)
add_library(graspkit::world_servo ALIAS graspkit_world_servo)
