graspkit_library(control DEPS graspkit::models SUNDIALS::arkode opencv_core opencv_imgproc TBB::tbb)
