# demcal_module(NAME target EXPORT_NAME name DEPS ...): one library per folder, sources globbed from
# src/ so a new law, rig or reader is a new file and nothing else; public headers in include/.
function(demcal_module)
  cmake_parse_arguments(M "" "NAME;EXPORT_NAME" "PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
  add_library(${M_NAME} ${srcs})
  add_library(demcal::${M_EXPORT_NAME} ALIAS ${M_NAME})
  set_target_properties(${M_NAME} PROPERTIES EXPORT_NAME ${M_EXPORT_NAME} OUTPUT_NAME ${M_NAME})
  target_include_directories(${M_NAME}
    PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(${M_NAME} PUBLIC ${M_PUBLIC_DEPS} PRIVATE ${M_PRIVATE_DEPS})
  target_compile_features(${M_NAME} PUBLIC cxx_std_20)
  install(TARGETS ${M_NAME} EXPORT demcalTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()
