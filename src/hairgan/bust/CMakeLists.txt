add_library(hairgan_bust
  bust.cc
  cranium_map.cc
  marching_tets.cc
  mesh_distance.cc
  obj_mesh.cc
  pose_bust.cc
  procedural_sdf.cc
  sdf_grid.cc
)
target_include_directories(hairgan_bust PUBLIC ${HAIRGAN_SRC})
target_link_libraries(hairgan_bust PUBLIC hairgan_core)

hairgan_add_test(hairgan_bust_test
  SOURCES bust_test.cc
  LIBS hairgan_bust hairgan_io)
