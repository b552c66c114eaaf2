add_library(cdpm_output
  csv_writer.cpp
  output_sink.cpp
  replacement_file.cpp
  plot_writer.cpp
  progress_bar.cpp
  selected_columns.cpp)
target_link_libraries(cdpm_output PUBLIC cdpm_options cdpm_refusal cdpm_manager fmt::fmt)
cdpm_stage_headers(cdpm_output runtime/output)
