# Every bench/<name>_bench.cpp is one benchmark program (Google Benchmark).
file(GLOB CT_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(src ${CT_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE ct_report benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE CT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             CT_CLI="$<TARGET_FILE:cartrailer>")
endforeach()
