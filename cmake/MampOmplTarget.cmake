# Debian's OMPL config only sets variables; wrap them in a target. Never use `pkg-config ompl`:
# it forces -std=c++14. Shared by the build (MampDependencies.cmake) and the installed package
# (mampConfig.cmake), whose exported targets name mamp::ompl.
find_package(ompl REQUIRED)
if(NOT TARGET mamp::ompl)
  add_library(mamp::ompl INTERFACE IMPORTED)
  set_target_properties(mamp::ompl PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${OMPL_INCLUDE_DIRS}"
    INTERFACE_LINK_LIBRARIES "${OMPL_LIBRARIES};Boost::serialization;Boost::filesystem;Boost::system")
endif()
