# train: losses, trainer, checkpoints, loader, distributed (DESIGN.md §6, §9). libtorch only.
add_library(hairgan_train
  distributed.cc
  evaluate_generator.cc
  loader.cc
  losses.cc
  run_training.cc
  trainer.cc
)
target_include_directories(hairgan_train PUBLIC ${HAIRGAN_SRC})
target_link_libraries(hairgan_train PUBLIC hairgan_net hairgan_dataset hairgan_eval hairgan_core
  ${TORCH_LIBRARIES} nlohmann_json::nlohmann_json)
target_compile_options(hairgan_train PRIVATE ${TORCH_CXX_FLAGS})

hairgan_add_test(hairgan_train_test
  SOURCES evaluate_generator_test.cc losses_test.cc trainer_test.cc
  LIBS hairgan_train)
if(HAIRGAN_BUILD_TESTS)
  add_executable(hairgan_train_dist_worker distributed_worker.cc)
  target_link_libraries(hairgan_train_dist_worker PRIVATE hairgan_train)
  add_dependencies(hairgan_train_test hairgan_train_dist_worker)
  target_compile_definitions(hairgan_train_test PRIVATE
    HAIRGAN_DIST_WORKER="$<TARGET_FILE:hairgan_train_dist_worker>")
endif()
