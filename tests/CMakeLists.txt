find_package(GTest REQUIRED)
include(GoogleTest)
graspkit_test_suite(models   DEPS graspkit::models)
# The tests that write or read videos and PNGs themselves link opencv_videoio/imgcodecs; the
# libraries do not (video goes through the plugin, analysis/video_io.hpp).
graspkit_test_suite(analysis DEPS graspkit::analysis graspkit::datasets opencv_videoio opencv_imgcodecs)
graspkit_test_suite(control  DEPS graspkit::control)
graspkit_test_suite(datasets DEPS graspkit::datasets graspkit::analysis opencv_videoio opencv_imgcodecs)
graspkit_test_suite(reports  DEPS graspkit::reports graspkit::datasets opencv_videoio opencv_imgcodecs)
graspkit_test_suite(cli      DEPS graspkit::models)
graspkit_test_suite(world    DEPS graspkit::world_servo)
# The controller must not link the simulated world (thesis §3.1: no model, no intrinsics). The
# link interface of graspkit::control is handed to the world tests, which assert it.
get_target_property(_control_links graspkit_control LINK_LIBRARIES)
get_target_property(_control_iface graspkit_control INTERFACE_LINK_LIBRARIES)
string(REPLACE ";" "," _control_all "${_control_links},${_control_iface}")
if(TARGET world_tests)
  target_compile_definitions(world_tests PRIVATE "GRASPKIT_CONTROL_LINKS=\"${_control_all}\"")
endif()
