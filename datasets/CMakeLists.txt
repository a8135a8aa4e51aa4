# The dataset generator: makes studies and gripper logs with ground truth from models/.
graspkit_library(datasets DEPS graspkit::models graspkit::analysis opencv_core opencv_imgproc yaml-cpp TBB::tbb)
