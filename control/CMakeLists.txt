graspkit_library(control DEPS graspkit::models ${OpenCV_LIBS} TBB::tbb)
