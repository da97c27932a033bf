# `cmake --build build --target salsa_make_textures` builds the texture recipe;
# the PNGs it makes are committed under assets/.
file(GLOB recipe_srcs CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/assets/recipe/*.cc)
if(recipe_srcs)
  add_executable(salsa_make_textures EXCLUDE_FROM_ALL ${recipe_srcs})
  target_link_libraries(salsa_make_textures PRIVATE ${OpenCV_LIBS})
endif()
