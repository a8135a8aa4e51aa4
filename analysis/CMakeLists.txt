graspkit_library(analysis DEPS graspkit::models ${OpenCV_LIBS} TBB::tbb)
