lightnav_add_module(report
  SOURCES src/top_view.cpp src/run_outputs.cpp src/bench_report.cpp src/map_outputs.cpp
    src/time_series_figure.cpp src/html_report.cpp src/replay_data.cpp src/replay_html.cpp
  PUBLIC_DEPS lightnav::studies
  PRIVATE_DEPS lightnav::vslam opencv_core opencv_imgproc opencv_imgcodecs)
