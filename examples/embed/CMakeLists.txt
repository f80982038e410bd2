# A program embedding mamp's pipeline with a planner of its own, built against an installed mamp:
#   cmake -S examples/embed -B build-embed -DCMAKE_PREFIX_PATH=<mamp's install prefix>
#   cmake --build build-embed && build-embed/embed scenes/koga1992.yaml plan.json
cmake_minimum_required(VERSION 3.16)
project(mamp_embed_example LANGUAGES CXX)

find_package(mamp 0.2 REQUIRED)

add_executable(embed embed.cpp)
target_link_libraries(embed PRIVATE mamp::sequencing)
target_compile_features(embed PRIVATE cxx_std_17)
target_compile_options(embed PRIVATE -Wall -Wextra -Wpedantic)
