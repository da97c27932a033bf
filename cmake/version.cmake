# SALSA_VERSION: `git describe` of the source tree, or the project version.
execute_process(
  COMMAND git describe --tags --always --dirty
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
  OUTPUT_VARIABLE SALSA_GIT_DESCRIBE
  OUTPUT_STRIP_TRAILING_WHITESPACE
  ERROR_QUIET)
if(SALSA_GIT_DESCRIBE)
  set(SALSA_VERSION "${PROJECT_VERSION}+${SALSA_GIT_DESCRIBE}")
else()
  set(SALSA_VERSION "${PROJECT_VERSION}")
endif()
