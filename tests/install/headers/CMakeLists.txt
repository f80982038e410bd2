# Compiles every header an installed mamp holds, each alone in its own translation unit, against
# the installed package only: a public header that needs an internal one (not installed) or
# forgets an include fails here. Warnings are errors.
cmake_minimum_required(VERSION 3.16)
project(mamp_header_check LANGUAGES CXX)

find_package(mamp 0.2 REQUIRED)

get_target_property(include_dirs mamp::core INTERFACE_INCLUDE_DIRECTORIES)
list(GET include_dirs 0 include_dir)
file(GLOB_RECURSE headers RELATIVE ${include_dir} CONFIGURE_DEPENDS ${include_dir}/mamp/*.h)
if(NOT headers)
  message(FATAL_ERROR "no mamp headers under ${include_dir}")
endif()
set(sources)
foreach(header IN LISTS headers)
  string(MAKE_C_IDENTIFIER ${header} name)
  set(source ${CMAKE_CURRENT_BINARY_DIR}/alone/${name}.cpp)
  file(WRITE ${source} "#include <${header}>\n")
  list(APPEND sources ${source})
endforeach()
list(LENGTH headers count)
message(STATUS "checking ${count} installed headers")
add_library(mamp_header_check OBJECT ${sources})
target_link_libraries(mamp_header_check PRIVATE mamp::sequencing)
target_compile_features(mamp_header_check PRIVATE cxx_std_17)
target_compile_options(mamp_header_check PRIVATE -Wall -Wextra -Wpedantic -Werror)
