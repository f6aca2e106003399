# bench/web (docs/web.md "Speed"): the web page's runs-list first paint with 10,000 runs and its plot of 1
# million samples, in headless Chromium against a real fsdynd. `make bench` runs the generated wrapper.
if(NOT TARGET fsdynd)
  return()
endif()
find_program(FSDYN_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/web_bench
     CONTENT "#!/bin/sh\nexec ${FSDYN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/web_bench.py $<TARGET_FILE:fsdynd> \"$@\"\n"
     FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
