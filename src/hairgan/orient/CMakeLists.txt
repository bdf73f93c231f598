add_library(hairgan_orient
  direction.cc
  lab_maps.cc
  orient_picture.cc
  orientation.cc
)
target_include_directories(hairgan_orient PUBLIC ${HAIRGAN_SRC} ${OpenCV_INCLUDE_DIRS})
target_link_libraries(hairgan_orient PUBLIC hairgan_core hairgan_io PRIVATE ${OpenCV_LIBS})

hairgan_add_test(hairgan_orient_test
  SOURCES orientation_test.cc direction_test.cc lab_maps_test.cc orient_picture_test.cc
  LIBS hairgan_orient)
