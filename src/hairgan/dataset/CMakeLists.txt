# dataset: voxelisation, poses, sample files, loader (DESIGN.md §3, §6).
add_library(hairgan_dataset
  samples.cc
)
target_include_directories(hairgan_dataset PUBLIC ${HAIRGAN_SRC})
target_link_libraries(hairgan_dataset PUBLIC hairgan_core PRIVATE nlohmann_json::nlohmann_json)

hairgan_add_test(hairgan_dataset_test
  SOURCES samples_test.cc
  LIBS hairgan_dataset)
