# Benchmarks reach into every stage.
include_directories(${PROJECT_SOURCE_DIR})
add_subdirectory(frontend)
add_subdirectory(analysis)
add_subdirectory(codegen)
add_subdirectory(solvers)
add_subdirectory(manager)
