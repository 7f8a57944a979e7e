# The installed package (README "Use as a library"): the ct_* libraries, their
# headers (include/cartrailer/<folder>/) under <prefix>/include/cartrailer/<folder>/, and one exported
# target cartrailer::cartrailer, so that a consumer writes only
#   find_package(cartrailer REQUIRED)
#   target_link_libraries(app PRIVATE cartrailer::cartrailer)
#   #include <cartrailer/io/pipeline.h>
# The public headers live in include/cartrailer/<folder>/ and include each
# other as "cartrailer/<folder>/x.h", in the tree and installed alike, so only
# the cartrailer/ prefix is on a consumer's include path and our header names
# cannot clash with theirs.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(CT_INSTALLED_FOLDERS model plan trajectory control estimate sim io report)
set(CT_INSTALLED_LIBRARIES ct_model ct_plan ct_trajectory ct_control ct_estimate ct_sim ct_io ct_report)

add_library(cartrailer_package INTERFACE)
set_target_properties(cartrailer_package PROPERTIES EXPORT_NAME cartrailer)
target_link_libraries(cartrailer_package INTERFACE ${CT_INSTALLED_LIBRARIES})
add_library(cartrailer::cartrailer ALIAS cartrailer_package)

foreach(lib IN LISTS CT_INSTALLED_LIBRARIES)
  target_include_directories(${lib} INTERFACE $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
endforeach()

install(TARGETS ${CT_INSTALLED_LIBRARIES} cartrailer_package
        EXPORT cartrailerTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT cartrailerTargets NAMESPACE cartrailer::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/cartrailer)

install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/cartrailer
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.h")

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/cartrailerConfig.cmake.in
  ${PROJECT_BINARY_DIR}/cartrailerConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/cartrailer)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cartrailerConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/cartrailerConfig.cmake ${PROJECT_BINARY_DIR}/cartrailerConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/cartrailer)

# A sanitized build's static libraries need the sanitizer runtime in the
# consumer's link, and the consumer's own code the same flags: Eigen picks
# its allocator by __SANITIZE_ADDRESS__, so a header-inlined destructor
# compiled without it frees what the library allocated the other way (an
# ODR violation ASan reports as a bad free).
if(CARTRAILER_SANITIZE)
  target_compile_options(cartrailer_package INTERFACE -fsanitize=address,undefined)
  target_link_options(cartrailer_package INTERFACE -fsanitize=address,undefined)
endif()
if(CARTRAILER_TSAN)
  target_compile_options(cartrailer_package INTERFACE -fsanitize=thread)
  target_link_options(cartrailer_package INTERFACE -fsanitize=thread)
endif()
