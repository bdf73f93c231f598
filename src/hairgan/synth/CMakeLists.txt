# synth: rough shape, orientation field, strand growth, synthesis (DESIGN.md §1, paper §6.2).
add_library(hairgan_synth
  crown_cover.cc
  rough_shape.cc
  mesh_file.cc
  orientation_field.cc
  growth.cc
  synthesize.cc
  synthesize_files.cc
  deform.cc
  fit_to_mask.cc
  fill_mask.cc
  trim_to_mask.cc
  warp_volume.cc
)
target_include_directories(hairgan_synth PUBLIC ${HAIRGAN_SRC})
# synthesize_files.cc reads the volume and maps and writes strand files and previews: io, render.
target_link_libraries(hairgan_synth PUBLIC hairgan_core hairgan_bust hairgan_io hairgan_render)

# The round trip on procedural hairstyles uses the hairgen and dataset layers (tests only).
hairgan_add_test(hairgan_synth_test
  SOURCES crown_cover_test.cc rough_shape_test.cc growth_test.cc synthesize_test.cc synthesize_files_test.cc deform_test.cc roundtrip_test.cc trim_to_mask_test.cc fit_to_mask_test.cc fill_mask_test.cc warp_volume_test.cc
  LIBS hairgan_synth hairgan_hairgen hairgan_dataset)
