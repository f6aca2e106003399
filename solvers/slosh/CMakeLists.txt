# fsdyn_slosh: two-phase VOF sloshing solver in a moving container (issue 5; docs/reference/sloshing-cfd.md 8.2).
# geometry/*.cc and tank/*.cc (curved tanks, issue 6) join the same library.
file(GLOB FSDYN_SLOSH_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*.cc
     ${CMAKE_CURRENT_SOURCE_DIR}/geometry/*.cc
     ${CMAKE_CURRENT_SOURCE_DIR}/tank/*.cc)
add_library(fsdyn_slosh STATIC ${FSDYN_SLOSH_SOURCES})
target_link_libraries(fsdyn_slosh PUBLIC fsdyn_common)
find_package(OpenMP)
if(OpenMP_CXX_FOUND)
  target_link_libraries(fsdyn_slosh PUBLIC OpenMP::OpenMP_CXX)
endif()
