add_library(hairgan_hairgen
  generate_hairstyle.cc
  hairstyle_params.cc
  hairstyle_stats.cc
  splat_preview.cc
)
target_include_directories(hairgan_hairgen PUBLIC ${HAIRGAN_SRC})
target_link_libraries(hairgan_hairgen PUBLIC hairgan_core hairgan_bust nlohmann_json::nlohmann_json)

hairgan_add_test(hairgan_hairgen_test
  SOURCES hairgen_test.cc
  LIBS hairgan_hairgen)
