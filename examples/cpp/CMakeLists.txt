# A program outside the medialoop build that uses the installed package:
#   cmake -S examples/cpp -B /tmp/consumer -DCMAKE_PREFIX_PATH=<prefix>
#   cmake --build /tmp/consumer && /tmp/consumer/medial_axis_example assets/hand480.off
cmake_minimum_required(VERSION 3.20)
project(medialoop_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(medialoop 0.1 REQUIRED)
add_executable(medial_axis_example main.cpp)
target_link_libraries(medial_axis_example PRIVATE medialoop::core)
target_compile_options(medial_axis_example PRIVATE -Wall -Wextra)
