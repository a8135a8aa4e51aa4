file(GLOB cli_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(grasp ${cli_srcs})
target_link_libraries(grasp PRIVATE graspkit::reports graspkit::datasets graspkit::world_servo graspkit::control graspkit::analysis
                      graspkit::models CLI11::CLI11 graspkit_warnings)
# Leave the executable at build/grasp, as the README promises.
set_target_properties(grasp PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
