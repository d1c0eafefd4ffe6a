find_package(OpenCV 4 REQUIRED COMPONENTS core imgcodecs)

lightnav_add_test(test_report
  SOURCES test_html_report.cpp test_time_series_figure.cpp
  DEPS lightnav::report lightnav::world opencv_core opencv_imgcodecs)

# report.html rendered by headless Chromium after real lightnav runs (skips without chromium).
lightnav_add_test(test_report_browser
  SOURCES test_report_browser.cpp ../end_to_end/cli_runner.cpp
  DEPS lightnav::common)
target_include_directories(test_report_browser PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../end_to_end)
target_compile_definitions(test_report_browser PRIVATE LIGHTNAV_BINARY="$<TARGET_FILE:lightnav>")
add_dependencies(test_report_browser lightnav)
