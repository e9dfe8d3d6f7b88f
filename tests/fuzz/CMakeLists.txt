# libFuzzer targets, configured only with -DDEMCAL_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++ (the top
# CMakeLists then skips tools/ and tests/). The io library is instrumented for coverage and checked
# by AddressSanitizer and UndefinedBehaviorSanitizer; the fuzzer target links libFuzzer's main.
# Run with scripts/fuzz.sh.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "DEMCAL_FUZZ needs clang++ (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()

set(DEMCAL_FUZZ_SANITIZERS -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
  -fno-omit-frame-pointer -g)
target_compile_options(demcal_io PRIVATE ${DEMCAL_FUZZ_SANITIZERS})
target_link_options(demcal_io INTERFACE -fsanitize=address,undefined)

add_executable(fuzz_deck_reader fuzz_deck_reader.cpp)
target_compile_options(fuzz_deck_reader PRIVATE -fsanitize=fuzzer,address,undefined -g)
target_link_options(fuzz_deck_reader PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(fuzz_deck_reader PRIVATE demcal_io)
