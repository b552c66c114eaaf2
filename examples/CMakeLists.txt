# The examples are source: installed under <prefix>/share/cdpm/examples for
# users to copy and run. Their tests live in tests/examples.
include(GNUInstallDirs)
install(DIRECTORY ./ DESTINATION ${CMAKE_INSTALL_DATADIR}/cdpm/examples FILES_MATCHING PATTERN "*.cdpm")
add_subdirectory(embedding)
