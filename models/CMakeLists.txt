graspkit_library(models DEPS Eigen3::Eigen Ceres::ceres yaml-cpp
                 SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense)
configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/graspkit/models/version_info.hpp @ONLY)
target_include_directories(graspkit_models PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated
                                                  ${CMAKE_BINARY_DIR}/generated)
add_dependencies(graspkit_models graspkit_git_hash)
if(GRASPKIT_SANITIZE)
  # Under ASan (__SANITIZE_ADDRESS__) Eigen stops trusting malloc's 16-byte alignment and uses its
  # handmade aligned allocator, while the system libceres was built without ASan: inline Eigen code
  # instantiated on both sides then frees the other's blocks ("free on address which was not
  # malloc()-ed" in ceres::Covariance). ASan's malloc is 16-byte aligned like glibc's, so say so.
  target_compile_definitions(graspkit_models PUBLIC EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()

add_subdirectory(world)
