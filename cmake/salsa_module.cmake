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

# salsa_tests(NAME DIR LIBS... [SHARDS N] [ALONE TEST...]): one GoogleTest binary
# from every *_test.cc (and *_util.cc helper) in DIR.
# By default every test is its own ctest test (gtest_discover_tests). With
# SALSA_WHOLE_BINARY_TESTS (the sanitizer build: `make sanitize`) the binary
# runs whole instead, in N ctest tests that each run one gtest shard
# (GTEST_TOTAL_SHARDS / GTEST_SHARD_INDEX; N = 1 without SHARDS): a sanitized
# process costs seconds to start, and one per test doubled the run. Each test
# named after ALONE (Suite.Name) is a ctest test of its own, started first, so
# the longest tests do not end up in one shard.
option(SALSA_WHOLE_BINARY_TESTS "Register each test binary whole (in shards), not one ctest test per test" OFF)
function(salsa_tests name dir)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "SHARDS" "ALONE")
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/${dir}/*_test.cc)
  if(NOT srcs)
    return()
  endif()
  # Shared test helpers beside the tests: *_util.cc.
  file(GLOB utils CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/${dir}/*_util.cc)
  list(APPEND srcs ${utils})
  add_executable(${name} ${srcs})
  target_link_libraries(${name} PRIVATE ${arg_UNPARSED_ARGUMENTS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    SALSA_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    SALSA_BINARY_DIR="${CMAKE_BINARY_DIR}")
  if(NOT SALSA_WHOLE_BINARY_TESTS)
    gtest_discover_tests(${name}
      WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
      PROPERTIES LABELS unit
      DISCOVERY_TIMEOUT 60)
    return()
  endif()
  if(NOT arg_SHARDS)
    set(arg_SHARDS 1)
  endif()
  set(filter "")
  foreach(test ${arg_ALONE})
    add_test(NAME ${name}.${test} COMMAND ${name} --gtest_brief=1 --gtest_filter=${test}
             WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
    # COST: ctest starts the costliest tests first, so the last ones to finish are short.
    set_tests_properties(${name}.${test} PROPERTIES LABELS unit TIMEOUT 3600 COST 1000)
    string(APPEND filter ":${test}")
  endforeach()
  if(filter)
    string(SUBSTRING "${filter}" 1 -1 filter)
    set(filter "--gtest_filter=-${filter}")
  endif()
  math(EXPR last "${arg_SHARDS} - 1")
  foreach(i RANGE ${last})
    set(test ${name}.shard${i}of${arg_SHARDS})
    add_test(NAME ${test} COMMAND ${name} --gtest_brief=1 ${filter} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
    set_tests_properties(${test} PROPERTIES LABELS unit TIMEOUT 3600 COST ${arg_SHARDS}
      ENVIRONMENT "GTEST_TOTAL_SHARDS=${arg_SHARDS};GTEST_SHARD_INDEX=${i}")
  endforeach()
endfunction()
