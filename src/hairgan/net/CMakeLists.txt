# net: Generator, Discriminator, fast inference, model files (DESIGN.md §4, §5). libtorch.
add_library(hairgan_net
  conv3d_direct.cc
  inference.cc
  model_file.cc
  networks.cc
  tfjs_graph.cc
  tfjs_image_model.cc
)
target_include_directories(hairgan_net PUBLIC ${HAIRGAN_SRC})
target_link_libraries(hairgan_net PUBLIC hairgan_core ${TORCH_LIBRARIES} nlohmann_json::nlohmann_json)
target_compile_options(hairgan_net PRIVATE ${TORCH_CXX_FLAGS})

hairgan_add_test(hairgan_net_test
  SOURCES networks_test.cc conv3d_direct_test.cc model_file_test.cc tfjs_graph_test.cc
  LIBS hairgan_net hairgan_io)
if(TARGET hairgan_net_test)
  # tfjs_graph_test runs the selfie model that scripts/setup.sh puts into models/ on examples/.
  target_compile_definitions(hairgan_net_test PRIVATE HAIRGAN_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endif()
