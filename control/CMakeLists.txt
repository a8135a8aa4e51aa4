graspkit_library(control DEPS graspkit::models SUNDIALS::arkode ${OpenCV_LIBS} TBB::tbb)
