# The A/B comparison report: reads a recorded database, compares the estimators per power level
# (settled values with autocorrelation-aware intervals, settling, jitter, force prediction) and
# writes tables (text, CSV, JSON), gnuplot figures and a self-contained HTML page. No DDS.
add_library(grindid_report
  src/advisory_tables.cpp
  src/base64.cpp
  src/batch_reference.cpp
  src/comparison.cpp
  src/gnuplot.cpp
  src/html_page.cpp
  src/plots.cpp
  src/report_options.cpp
  src/report_tables.cpp
  src/run_data.cpp
  src/run_report.cpp
  src/segment_metrics.cpp
  src/segment_trace.cpp
  src/segments.cpp
  src/source_analysis.cpp
  src/statistics.cpp
  src/table.cpp)
# Only the flag bits of the estimation core are used, so its headers suffice.
target_include_directories(grindid_report PUBLIC include
  ${PROJECT_SOURCE_DIR}/common/estimation/include)
target_link_libraries(grindid_report PUBLIC grindid_store grindid_analysis PRIVATE grindid_config grindid_process)
