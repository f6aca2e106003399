# fsdyn_couple: the flexible rig coupled with the sloshing solver (docs/reference/flexible-rig.md 5.1-5.4, P4), and
# the rigid SATELL rig with CFD tanks (rig_cfd*, docs/rig_cfd.md).
# Links both solver libraries so that neither depends on the other.
if(NOT TARGET fsdyn_flex OR NOT TARGET fsdyn_slosh OR NOT TARGET fsdyn_rig)
  message(STATUS "fsdyn_couple skipped: needs the flex and slosh solvers in FSDYN_SOLVERS")
  return()
endif()
file(GLOB FSDYN_COUPLE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(fsdyn_couple STATIC ${FSDYN_COUPLE_SOURCES})
target_link_libraries(fsdyn_couple PUBLIC fsdyn_flex fsdyn_slosh fsdyn_rig)

# jobs/CMakeLists.txt links it into fsdyn_jobs (FSDYN_HAVE_COUPLE) so that the flex job offers the SLOSH liquid.
