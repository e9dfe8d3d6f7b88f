# One Catch2 executable per module, sources globbed, each test case registered with CTest.
include(Catch)
add_library(demcal_test_main STATIC test_main.cpp)
target_link_libraries(demcal_test_main PUBLIC Catch2::Catch2)

# Paths the tests need: the sample decks, the broken-deck corpus, the demcal binary.
set(DEMCAL_TEST_DEFS
  DEMCAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  DEMCAL_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  DEMCAL_BINARY="$<TARGET_FILE:demcal>")

function(demcal_test_suite name dir)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(NOT srcs)
    return()
  endif()
  add_executable(${name} ${srcs})
  target_link_libraries(${name} PRIVATE demcal_test_main ${ARGN})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/io/src
    ${PROJECT_SOURCE_DIR}/refsolver/src ${PROJECT_SOURCE_DIR}/libcalib/src)
  target_compile_definitions(${name} PRIVATE ${DEMCAL_TEST_DEFS})
  catch_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endfunction()

demcal_test_suite(demcal_io_tests io demcal_io fmt::fmt nlohmann_json::nlohmann_json)
demcal_test_suite(demcal_refsolver_tests refsolver demcal_refsolver demcal_io fmt::fmt)
demcal_test_suite(demcal_calib_tests calib demcal_calib demcal_refsolver demcal_io fmt::fmt nlohmann_json::nlohmann_json)
demcal_test_suite(demcal_cli_tests cli demcal_calib fmt::fmt nlohmann_json::nlohmann_json)
add_dependencies(demcal_cli_tests demcal)
# The command's progress display, tested in-process (its lines in a log depend on wall time).
target_sources(demcal_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/tools/demcal/progress.cpp)
target_include_directories(demcal_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/tools/demcal)

# The installed-package door: install into a temporary prefix, build samples/consumer against it, run it.
add_test(NAME consumer_against_installed_package
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer
    -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer_test.cmake)
set_tests_properties(consumer_against_installed_package PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)

# The recording generator's hidden laws against closed forms (samples/diagnosis/README.md).
add_test(NAME recording_generator_self_test
  COMMAND demcal-recording-generator --deck ${PROJECT_SOURCE_DIR}/samples/diagnosis/deck.xml --self-test)
