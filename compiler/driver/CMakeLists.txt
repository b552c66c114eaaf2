# Subcommand files register themselves (a static CommandRegistrar each).
file(GLOB CDPM_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_command.cpp)
add_executable(cdpm main.cpp console.cpp run_support.cpp run_system.cpp solver_type_option.cpp usage_suggestions.cpp
                    ${CDPM_COMMAND_SOURCES})
target_compile_definitions(cdpm PRIVATE CDPM_VERSION="${PROJECT_VERSION}")
target_link_libraries(cdpm PRIVATE cdpm_options CLI11::CLI11 cdpm_parse cdpm_sema cdpm_analysis cdpm_jit cdpm_link
                                   cdpm_integrators cdpm_output cdpm_manager cdpm_system cdpm_mpi_transport)
cdpm_stage_headers(cdpm compiler/driver)
