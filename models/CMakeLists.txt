graspkit_library(models DEPS Eigen3::Eigen Ceres::ceres yaml-cpp
                 SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense)
configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/graspkit/models/version_info.hpp @ONLY)
target_include_directories(graspkit_models PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_subdirectory(world)
