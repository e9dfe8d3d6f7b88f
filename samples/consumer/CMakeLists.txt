# A tiny project of a user's own that links demcal's libraries through the installed CMake package:
#   cmake -S samples/consumer -B build-consumer -DCMAKE_PREFIX_PATH=/where/demcal/was/installed
cmake_minimum_required(VERSION 3.25)
project(demcal_consumer LANGUAGES CXX)
find_package(demcal 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE demcal::io demcal::refsolver demcal::calib)
