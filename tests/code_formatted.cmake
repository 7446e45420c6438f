# Every C++ file is as .clang-format lays it out (clang-format-14, installed by scripts/install-deps.sh):
# the style is applied once and kept, so that a change's diff holds its change only.
find_program(CLANG_FORMAT clang-format-14)
if(NOT CLANG_FORMAT)
  message(FATAL_ERROR "clang-format-14 not found (scripts/install-deps.sh installs it)")
endif()
set(sources "")
foreach(folder core sim maps learning dynamics planners experiments notebooks_cpp tests)
  file(GLOB_RECURSE found ${SOURCE_DIR}/${folder}/*.h ${SOURCE_DIR}/${folder}/*.cpp)
  list(APPEND sources ${found})
endforeach()
execute_process(COMMAND ${CLANG_FORMAT} --style=file --dry-run -Werror ${sources}
                RESULT_VARIABLE status ERROR_VARIABLE problems)
if(NOT status EQUAL 0)
  string(REGEX MATCHALL "[^\n]*: error: [^\n]*" first "${problems}")
  list(LENGTH first count)
  list(SUBLIST first 0 5 shown)
  message(FATAL_ERROR "${count} place(s) not formatted as .clang-format says (run clang-format-14 -i on the file): ${shown}")
endif()
