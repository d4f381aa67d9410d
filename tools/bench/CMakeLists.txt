# Benchmarks print figures; they are not tests. Each bench_*.cpp is one Google Benchmark program.
find_package(benchmark REQUIRED)
file(GLOB POWDERTWIN_BENCHES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(_bench IN LISTS POWDERTWIN_BENCHES)
  get_filename_component(_name ${_bench} NAME_WE)
  add_executable(${_name} ${_bench})
  target_link_libraries(${_name} PRIVATE powdertwin_analysis powdertwin_dem benchmark::benchmark powdertwin_warnings)
  target_compile_definitions(${_name} PRIVATE POWDERTWIN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
