# An outside project using the installed magrains package (tests/install/install_test.sh).
cmake_minimum_required(VERSION 3.25)
project(magrains_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
# Only the layers that run and analyse scenes: none of libpng, FreeType or Cairo is looked for.
find_package(magrains 0.1 REQUIRED COMPONENTS run)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE magrains::run)
