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
target_link_libraries(graspkit_world_servo PUBLIC graspkit::world graspkit::control TBB::tbb PRIVATE NLopt::nlopt graspkit_warnings)
add_library(graspkit::world_servo ALIAS graspkit_world_servo)

# ViSP 3.5 (Debian's libvisp-*-dev ship no CMake config): the calibrated IBVS baseline of issue 8,
# which knows the true model, links it here — never graspkit::control.
find_path(VISP_INCLUDE_DIR visp3/vs/vpServo.h PATH_SUFFIXES ${CMAKE_LIBRARY_ARCHITECTURE} REQUIRED)
find_library(VISP_VS_LIBRARY visp_vs REQUIRED)
find_library(VISP_FEATURES_LIBRARY visp_visual_features REQUIRED)
find_library(VISP_CORE_LIBRARY visp_core REQUIRED)
target_include_directories(graspkit_world_servo SYSTEM PRIVATE ${VISP_INCLUDE_DIR})
# ViSP 3.5's headers are not valid C++20: the one file that includes them is built as C++17.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/servo/src/visp_law.cpp PROPERTIES COMPILE_OPTIONS "-std=c++17")
target_link_libraries(graspkit_world_servo PRIVATE ${VISP_VS_LIBRARY} ${VISP_FEATURES_LIBRARY} ${VISP_CORE_LIBRARY})
