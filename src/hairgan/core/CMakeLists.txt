add_library(hairgan_core
  errors.cc
  file_util.cc
  model_space.cc
  npy.cc
  pose.cc
  resample_volume.cc
  progress.cc
  shipped_files.cc
  random.cc
  threads.cc
  memory.cc
  types.cc
)
target_include_directories(hairgan_core PUBLIC ${HAIRGAN_SRC})
target_link_libraries(hairgan_core PUBLIC Eigen3::Eigen Threads::Threads)
# The search order of shipped files (shipped_files.h) names the source and install trees.
include(GNUInstallDirs)
set_source_files_properties(shipped_files.cc PROPERTIES COMPILE_DEFINITIONS
  "HAIRGAN_SOURCE_DIR=\"${CMAKE_SOURCE_DIR}\";HAIRGAN_INSTALL_DATADIR=\"${CMAKE_INSTALL_FULL_DATADIR}\"")

hairgan_add_test(hairgan_core_test
  SOURCES model_space_test.cc npy_test.cc pose_test.cc resample_volume_test.cc shipped_files_test.cc core_misc_test.cc
  LIBS hairgan_core)
if(TARGET hairgan_core_test)
  target_compile_definitions(hairgan_core_test PRIVATE HAIRGAN_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endif()
