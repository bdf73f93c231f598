cmake_minimum_required(VERSION 3.18)
project(hairgan VERSION 0.1.0 LANGUAGES CXX)

# Options (DESIGN.md §8). The training-only build (HAIRGAN_WITH_VISION=OFF) needs libtorch and
# header-only libraries alone, so it builds on a GPU machine with a CUDA libtorch and nothing else.
option(HAIRGAN_WITH_TORCH "Build the libtorch layers (net, train) and the commands that need them" ON)
option(HAIRGAN_WITH_VISION "Build what needs OpenCV, dlib and OpenVDB (orient, training pairs, photo, pipeline, .vdb files)" ON)
option(HAIRGAN_BUILD_TESTS "Build the unit tests" ON)
option(HAIRGAN_BUILD_BENCH "Build the benchmarks in bench/" ON)
option(HAIRGAN_SANITIZE "Build with AddressSanitizer and UBSan (for the fuzz tests)" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
add_compile_options(-Wall -Wextra -Wno-unused-parameter)
if(HAIRGAN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
if(HAIRGAN_WITH_TORCH)
  find_package(Torch REQUIRED)
endif()
find_package(PNG REQUIRED)
if(HAIRGAN_WITH_VISION)
  find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs calib3d)
endif()
if(HAIRGAN_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  include(GoogleTest)
  # Rules that run (docs/STYLE.md): includes follow the layer order, C++ matches .clang-format.
  add_test(NAME style.IncludeLayers
           COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/tests/check_include_layers.py
                   ${CMAKE_CURRENT_SOURCE_DIR})
  add_test(NAME style.ClangFormat
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/check_format.sh ${CMAKE_CURRENT_SOURCE_DIR})
  # The reduced configurations and the fuzzers under sanitizers, each in a scratch build of this
  # source tree with one compile job (they run beside the other tests): from the full build only.
  if(HAIRGAN_WITH_TORCH AND HAIRGAN_WITH_VISION)
    add_test(NAME ci.BuildWithoutTorchAndVision
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/check_build_config.sh
                     ${CMAKE_CURRENT_SOURCE_DIR} off off)
    add_test(NAME ci.BuildTrainingOnly
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/check_build_config.sh
                     ${CMAKE_CURRENT_SOURCE_DIR} on off)
    add_test(NAME ci.FuzzStrandReaders
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/check_fuzz_asan.sh
                     ${CMAKE_CURRENT_SOURCE_DIR} 30)
    set_tests_properties(ci.BuildWithoutTorchAndVision ci.BuildTrainingOnly ci.FuzzStrandReaders
                         PROPERTIES TIMEOUT 1200 ENVIRONMENT HAIRGAN_CHECK_JOBS=1)
  endif()
endif()

set(HAIRGAN_SRC ${CMAKE_CURRENT_SOURCE_DIR}/src)

# hairgan_add_test(NAME sources... LIBS libs...): one test binary per layer (STYLE.md §8).
function(hairgan_add_test name)
  if(NOT HAIRGAN_BUILD_TESTS)
    return()
  endif()
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE HAIRGAN_TEST_BUILD=1)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 600)
endfunction()

# Layers, bottom to top (docs/DESIGN.md §8); each builds when its folder has a CMakeLists.txt.
# "vision" layers need OpenCV / dlib / OpenVDB; "torch" layers need libtorch. The rest need only
# Eigen, libpng and header-only libraries, so the training-only build keeps them.
set(HAIRGAN_LAYERS core io bust hairgen render viewer orient dataset eval net train photo synth pipeline)
set(HAIRGAN_VISION_LAYERS orient photo pipeline)
set(HAIRGAN_TORCH_LAYERS net train pipeline)  # pipeline runs the generator (net)
foreach(layer ${HAIRGAN_LAYERS})
  if(NOT EXISTS ${HAIRGAN_SRC}/hairgan/${layer}/CMakeLists.txt)
    continue()
  endif()
  if(layer IN_LIST HAIRGAN_VISION_LAYERS AND NOT HAIRGAN_WITH_VISION)
    continue()
  endif()
  if(layer IN_LIST HAIRGAN_TORCH_LAYERS AND NOT HAIRGAN_WITH_TORCH)
    continue()
  endif()
  add_subdirectory(src/hairgan/${layer})
endforeach()
add_subdirectory(src/hairgan/cli)
if(HAIRGAN_BUILD_BENCH)
  add_subdirectory(bench)
endif()
