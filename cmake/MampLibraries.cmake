# The three layers a plugin or an embedding program links (mamp::core, mamp::planners,
# mamp::sequencing) are shared libraries: a plugin loaded into the mamp program then resolves
# its symbols against the very libraries the program runs, so both share one planner registry.
include(GNUInstallDirs)

# The installed program and libraries find their libraries next to themselves, wherever the
# prefix is.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

# Call after add_library(target SHARED ...). Gives it the alias mamp::<export_name> (the name
# the installed package exports), a versioned soname, and its headers' include directory.
function(mamp_shared_library target export_name)
  add_library(mamp::${export_name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES
    EXPORT_NAME ${export_name}
    VERSION ${PROJECT_VERSION}
    SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  # Calls inside the library may be inlined as in a static build: nothing outside may replace
  # (interpose) its functions.
  target_compile_options(${target} PRIVATE -fno-semantic-interposition)
endfunction()
