# What every integration algorithm declares about itself, its properties and
# their ranges: plain C++, no SUNDIALS or Boost, so the front end can use it.
add_library(cdpm_catalogue algorithm_info.cpp algorithm_catalogue.cpp property_settings.cpp algorithm_table.cpp)
target_link_libraries(cdpm_catalogue PUBLIC cdpm_options)
cdpm_stage_headers(cdpm_catalogue runtime/catalogue)
