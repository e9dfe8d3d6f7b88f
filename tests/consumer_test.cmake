# Installs the build into a fresh prefix, configures and builds samples/consumer against the
# installed package (find_package(demcal)), runs it on the Kung Pao deck and checks its output:
# the deck edited and read back, a virtual test and a sweep with its fit (which links Ceres).
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK_DIR}/prefix)
run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/samples/consumer -B ${WORK_DIR}/build -G Ninja
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix)
run(${CMAKE_COMMAND} --build ${WORK_DIR}/build)
run(${WORK_DIR}/build/consumer ${SOURCE_DIR}/samples/kung-pao/deck.xml ${WORK_DIR}/out.xml)
if(NOT last_output MATCHES "Chicken: mass [0-9.e-]+ kg" OR NOT last_output MATCHES "= 0.42 after writing"
   OR NOT last_output MATCHES "rebound of Chicken on PMMA: [0-9.]+ mm")
  message(FATAL_ERROR "unexpected consumer output:\n${last_output}")
endif()
# The sweep links the fitting (Ceres, Boost) through the package: its reading is the first look's
# restitution (0.5342 on 1000 drops) to within what 20 drops a point know.
if(NOT last_output MATCHES "restitution Chicken-PMMA at 50.5 mm: (0\\.[0-9]+)")
  message(FATAL_ERROR "the consumer's sweep read no restitution:\n${last_output}")
endif()
if(CMAKE_MATCH_1 LESS 0.48 OR CMAKE_MATCH_1 GREATER 0.59)
  message(FATAL_ERROR "the consumer's sweep read restitution ${CMAKE_MATCH_1}, expected 0.48 to 0.59:\n${last_output}")
endif()
if(NOT EXISTS ${WORK_DIR}/prefix/bin/demcal)
  message(FATAL_ERROR "the demcal command was not installed")
endif()
message(STATUS "consumer output:\n${last_output}")
