graspkit_library(reports DEPS graspkit::analysis graspkit::control graspkit::world_servo PkgConfig::PLPLOT)
# `grasp demo` reads the shipped sample data from the source tree unless told otherwise.
target_compile_definitions(graspkit_reports PRIVATE GRASPKIT_DEFAULT_DATA_DIR="${PROJECT_SOURCE_DIR}/datasets")
