add_library(cdpm_options INTERFACE)
# -Werror=switch: a switch over an enum (ir::Op above all) that misses a value
# fails the build, so it names every place a new kind must be handled.
target_compile_options(cdpm_options INTERFACE -Wall -Wextra -Wpedantic -Werror=switch)
# The public headers (include/cdpm) are the one folder every target sees;
# each stage's own headers come with its library (cmake/CdpmLayers.cmake).
target_include_directories(cdpm_options INTERFACE ${PROJECT_SOURCE_DIR}/include)
if(CDPM_SANITIZE)
  target_compile_options(cdpm_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                -fno-sanitize-recover=undefined)
  target_link_options(cdpm_options INTERFACE -fsanitize=address,undefined)
endif()
if(CDPM_SANITIZE_THREAD)
  target_compile_options(cdpm_options INTERFACE -fsanitize=thread)
  target_link_options(cdpm_options INTERFACE -fsanitize=thread)
endif()
