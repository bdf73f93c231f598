# train: losses (DESIGN.md §6). libtorch.
add_library(hairgan_train
  losses.cc
)
target_include_directories(hairgan_train PUBLIC ${HAIRGAN_SRC})
target_link_libraries(hairgan_train PUBLIC hairgan_net)
target_compile_options(hairgan_train PRIVATE ${TORCH_CXX_FLAGS})

hairgan_add_test(hairgan_train_test
  SOURCES losses_test.cc
  LIBS hairgan_train)
