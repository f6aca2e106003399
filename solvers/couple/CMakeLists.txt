# fsdyn_couple: the flexible rig coupled with the sloshing solver (specs/seed-flexible-rig.md 5.1-5.4, P4).
# Links both solver libraries so that neither depends on the other.
if(NOT TARGET fsdyn_flex OR NOT TARGET fsdyn_slosh)
  message(STATUS "fsdyn_couple skipped: needs the flex and slosh solvers in FSDYN_SOLVERS")
  return()
endif()
file(GLOB FSDYN_COUPLE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(fsdyn_couple STATIC ${FSDYN_COUPLE_SOURCES})
target_link_libraries(fsdyn_couple PUBLIC fsdyn_flex fsdyn_slosh)

# The flex job (jobs/flex_job.cc) offers the SLOSH liquid when fsdyn_jobs links this library. jobs/ is
# configured after the solver folders and its CMakeLists links only fsdyn_<solver> for a <solver>_job.cc, so
# the link is added at the end of the top-level configure (the pattern of tests/flex/CMakeLists.txt).
function(couple_link_jobs)
  if(TARGET fsdyn_jobs)
    target_link_libraries(fsdyn_jobs PUBLIC fsdyn_couple)
    target_compile_definitions(fsdyn_jobs PUBLIC FSDYN_HAVE_COUPLE)
  endif()
endfunction()
cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL couple_link_jobs)
