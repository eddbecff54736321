find_package(benchmark REQUIRED)

# Google Benchmark micro-benchmarks of the hot parts.
add_executable(wavesph_micro_bench micro_benchmarks.cpp)
target_link_libraries(wavesph_micro_bench PRIVATE wavesph_io benchmark::benchmark)

# Throughput harness: particle-steps per second of whole cases on 1 and 2 threads, in one run.
add_executable(wavesph_throughput throughput.cpp)
target_link_libraries(wavesph_throughput PRIVATE wavesph_run)
target_compile_definitions(wavesph_throughput PRIVATE WAVESPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
