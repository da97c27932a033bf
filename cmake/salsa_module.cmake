# salsa_module(NAME DIR DEPS...): a static library from every .cc in DIR.
# One library per folder, so a half-written file in one folder never breaks
# the build of another (and the folder says what a file may include).
function(salsa_module name dir)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/${dir}/*.cc)
  if(srcs)
    add_library(${name} STATIC ${srcs})
    target_include_directories(${name} PUBLIC ${CMAKE_SOURCE_DIR})
    target_link_libraries(${name} PUBLIC ${ARGN})
  else()
    add_library(${name} INTERFACE)
    target_include_directories(${name} INTERFACE ${CMAKE_SOURCE_DIR})
    target_link_libraries(${name} INTERFACE ${ARGN})
  endif()
endfunction()

# salsa_tests(NAME DIR LIBS...): one GoogleTest binary from every *_test.cc (and
# *_util.cc helper) in DIR.
function(salsa_tests name dir)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/${dir}/*_test.cc)
  if(NOT srcs)
    return()
  endif()
  # Shared test helpers beside the tests: *_util.cc.
  file(GLOB utils CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/${dir}/*_util.cc)
  list(APPEND srcs ${utils})
  add_executable(${name} ${srcs})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    SALSA_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    SALSA_BINARY_DIR="${CMAKE_BINARY_DIR}")
  gtest_discover_tests(${name}
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
    PROPERTIES LABELS unit
    DISCOVERY_TIMEOUT 60)
endfunction()
