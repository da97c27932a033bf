# assets/recipe: the texture recipe as a library (salsa_recipe, used by
# `salsa generate`) and `cmake --build build --target salsa_make_textures`,
# which writes the PNGs committed under assets/.
add_library(salsa_recipe STATIC ${CMAKE_SOURCE_DIR}/assets/recipe/textures.cc)
target_include_directories(salsa_recipe PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(salsa_recipe PUBLIC ${OpenCV_LIBS})
add_executable(salsa_make_textures EXCLUDE_FROM_ALL ${CMAKE_SOURCE_DIR}/assets/recipe/make_textures.cc)
target_link_libraries(salsa_make_textures PRIVATE salsa_recipe)
