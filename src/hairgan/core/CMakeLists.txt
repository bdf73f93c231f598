add_library(hairgan_core
  errors.cc
  file_util.cc
  model_space.cc
  npy.cc
  pose.cc
  progress.cc
  random.cc
  threads.cc
  memory.cc
  types.cc
)
target_include_directories(hairgan_core PUBLIC ${HAIRGAN_SRC})
target_link_libraries(hairgan_core PUBLIC Eigen3::Eigen Threads::Threads)

hairgan_add_test(hairgan_core_test
  SOURCES model_space_test.cc npy_test.cc pose_test.cc core_misc_test.cc
  LIBS hairgan_core)
