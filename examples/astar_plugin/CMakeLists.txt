# An example mamp plugin, built outside mamp's tree against an installed mamp:
#   cmake -S examples/astar_plugin -B build-astar -DCMAKE_PREFIX_PATH=<mamp's install prefix>
#   cmake --build build-astar
# gives build-astar/libmamp_astar.so (docs/plugins.md).
cmake_minimum_required(VERSION 3.16)
project(mamp_astar_plugin LANGUAGES CXX)

find_package(mamp 0.2 REQUIRED)

mamp_add_plugin(mamp_astar SOURCES astar_plugin.cpp weighted_astar.cpp)
target_compile_options(mamp_astar PRIVATE -Wall -Wextra -Wpedantic)
