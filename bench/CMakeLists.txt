find_package(benchmark REQUIRED)
# Every bench/*_bench.cpp is its own executable, linked against all graspkit libraries.
file(GLOB bench_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(src ${bench_srcs})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE graspkit::reports graspkit::datasets graspkit::world_servo graspkit::control
                        graspkit::analysis graspkit::models NLopt::nlopt benchmark::benchmark opencv_videoio opencv_imgcodecs
                        graspkit_warnings)
  target_compile_definitions(${name} PRIVATE GRASPKIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
endforeach()
