# Run by `cmake --install` (cmake/install.cmake): copies src/<folder>/*.h to
# CT_DESTINATION/<folder>/ with every `#include "<folder>/x.h"` of one of
# CT_FOLDERS rewritten to `#include "cartrailer/<folder>/x.h"`.
string(REPLACE ";" "|" folders_regex "${CT_FOLDERS}")
foreach(folder IN LISTS CT_FOLDERS)
  file(GLOB headers "${CT_SOURCE_DIR}/${folder}/*.h")
  foreach(header IN LISTS headers)
    get_filename_component(name "${header}" NAME)
    file(READ "${header}" text)
    string(REGEX REPLACE "#include \"(${folders_regex})/" "#include \"cartrailer/\\1/" text "${text}")
    set(target "${CT_DESTINATION}/${folder}/${name}")
    message(STATUS "Installing: ${target}")
    file(WRITE "${target}" "${text}")
  endforeach()
endforeach()
