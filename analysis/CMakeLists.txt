graspkit_library(analysis DEPS graspkit::models opencv_core opencv_imgproc TBB::tbb PRIVATE_DEPS ${CMAKE_DL_LIBS})

# The video plugin (graspkit/analysis/video_io.hpp): the only target that links opencv_videoio,
# loaded with dlopen on the first video opened or created, so the programs that never touch a
# video do not load its ~240 shared libraries at start. So no library links opencv_videoio or
# opencv_imgcodecs (not ${OpenCV_LIBS}, which holds every component found); the sanitizer build
# links without --as-needed, so naming them anywhere would put them back into grasp.
add_library(graspkit_video MODULE video_plugin/opencv_video.cpp)
target_include_directories(graspkit_video PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(graspkit_video PRIVATE opencv_videoio opencv_core graspkit_warnings)
set_target_properties(graspkit_video PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_compile_definitions(graspkit_analysis PRIVATE GRASPKIT_VIDEO_PLUGIN_PATH="$<TARGET_FILE:graspkit_video>")
add_dependencies(graspkit_analysis graspkit_video)
