# libFuzzer targets (configure with CC=clang CXX=clang++ -DGRASPKIT_FUZZ=ON in a separate build
# dir). The reader's sources are compiled into the fuzzer itself so they get coverage
# instrumentation; the rest of graspkit is not needed.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "GRASPKIT_FUZZ needs clang (CC=clang CXX=clang++)")
endif()
add_executable(csv_fuzz csv_fuzz.cpp
  ${PROJECT_SOURCE_DIR}/analysis/src/csv.cpp
  ${PROJECT_SOURCE_DIR}/models/src/error.cpp
  ${PROJECT_SOURCE_DIR}/models/src/file_io.cpp)
target_include_directories(csv_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/analysis/include ${PROJECT_SOURCE_DIR}/models/include)
target_compile_options(csv_fuzz PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -g -O1)
target_link_options(csv_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)

add_executable(yaml_fuzz yaml_fuzz.cpp
  ${PROJECT_SOURCE_DIR}/models/src/yaml_io.cpp
  ${PROJECT_SOURCE_DIR}/models/src/error.cpp
  ${PROJECT_SOURCE_DIR}/models/src/file_io.cpp)
target_include_directories(yaml_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/models/include)
target_link_libraries(yaml_fuzz PRIVATE yaml-cpp)
target_compile_options(yaml_fuzz PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -g -O1)
target_link_options(yaml_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
