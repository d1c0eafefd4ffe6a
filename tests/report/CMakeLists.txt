find_package(OpenCV 4 REQUIRED COMPONENTS core imgcodecs)

lightnav_add_test(test_report
  SOURCES test_html_report.cpp test_time_series_figure.cpp test_bench_csv.cpp test_replay.cpp
  DEPS lightnav::report lightnav::world opencv_core opencv_imgcodecs)

# Through the CLI: a run folder's report files, and report.html rendered by headless Chromium (those
# tests skip, with a message, without chromium).
lightnav_add_test(test_report_cli
  SOURCES test_run_report_files.cpp test_report_browser.cpp test_report_replay.cpp headless_chromium.cpp
    ../end_to_end/cli_runner.cpp
  DEPS lightnav::common)
target_include_directories(test_report_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../end_to_end)
target_compile_definitions(test_report_cli PRIVATE LIGHTNAV_BINARY="$<TARGET_FILE:lightnav>")
add_dependencies(test_report_cli lightnav)
