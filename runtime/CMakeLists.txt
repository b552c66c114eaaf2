add_subdirectory(model)
add_subdirectory(integrators)
add_subdirectory(output)
add_subdirectory(manager)
