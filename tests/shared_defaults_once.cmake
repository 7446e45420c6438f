# The shared defaults (core/shared_defaults.h: voxel size 0.08 m, collision radius 0.35 m, sensor
# range 5 m) are not written again as literals in an assignment anywhere outside their one
# definition (the range: in an assignment to a name that says range).
file(GLOB_RECURSE sources ${SOURCE_DIR}/core/*.h ${SOURCE_DIR}/core/*.cpp ${SOURCE_DIR}/sim/*.h ${SOURCE_DIR}/sim/*.cpp
     ${SOURCE_DIR}/maps/*.h ${SOURCE_DIR}/maps/*.cpp ${SOURCE_DIR}/learning/*.h ${SOURCE_DIR}/learning/*.cpp
     ${SOURCE_DIR}/dynamics/*.h ${SOURCE_DIR}/dynamics/*.cpp ${SOURCE_DIR}/planners/*.h ${SOURCE_DIR}/planners/*.cpp
     ${SOURCE_DIR}/experiments/*.h ${SOURCE_DIR}/experiments/*.cpp)
set(found "")
foreach(source ${sources})
  if(source MATCHES "shared_defaults\\.h$")
    continue()
  endif()
  file(STRINGS ${source} lines REGEX "(= *0\\.(08|35)f?;)|(range[A-Za-z_]* *= *5(\\.0*)?f?;)")
  foreach(line ${lines})
    list(APPEND found "${source}: ${line}")
  endforeach()
endforeach()
if(found)
  message(FATAL_ERROR "a shared default written as a literal (use core/shared_defaults.h): ${found}")
endif()
