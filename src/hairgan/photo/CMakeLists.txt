# photo: face landmarks (dlib), alignment to the bust, hair mask, photo → X (paper §6.1).
find_package(dlib REQUIRED)
add_library(hairgan_photo
  align.cc
  cranium_fit.cc
  evaluate_masks.cc
  face.cc
  growth_prior.cc
  hair_mask.cc
  photo_files.cc
  photo_to_maps.cc
  read_photo.cc
  user_mask.cc
)
target_include_directories(hairgan_photo PUBLIC ${HAIRGAN_SRC} ${OpenCV_INCLUDE_DIRS})
target_link_libraries(hairgan_photo
  PUBLIC hairgan_core hairgan_io hairgan_bust hairgan_orient hairgan_eval
  PRIVATE ${OpenCV_LIBS} dlib::dlib)
# The learned person matte (person_matte.h) runs on the net layer's TF.js runner, so it is built
# when libtorch is (HAIRGAN_WITH_TORCH).
if(TARGET hairgan_net)
  target_sources(hairgan_photo PRIVATE person_matte.cc)
  target_link_libraries(hairgan_photo PUBLIC hairgan_net)
  target_compile_definitions(hairgan_photo PRIVATE HAIRGAN_HAS_PERSON_MATTE=1)
endif()

hairgan_add_test(hairgan_photo_test
  SOURCES align_test.cc cranium_fit_test.cc evaluate_masks_test.cc growth_prior_test.cc hair_mask_test.cc photo_files_test.cc photo_test.cc user_mask_test.cc
  LIBS hairgan_photo hairgan_io ${OpenCV_LIBS})
if(TARGET hairgan_photo_test)
  target_compile_definitions(hairgan_photo_test PRIVATE
    HAIRGAN_EXAMPLES_DIR="${CMAKE_SOURCE_DIR}/examples"
    HAIRGAN_HAIR_MASKS_DIR="${CMAKE_SOURCE_DIR}/tests/data/hair_masks")
endif()
if(TARGET hairgan_photo_test AND TARGET hairgan_net)
  target_sources(hairgan_photo_test PRIVATE person_matte_test.cc)
endif()
