# lightnav::studies — what drives the rig for more than one run: the bench runner (scenarios x
# targets x planners, shards), the mapping drive and its route (`lightnav map`), and the export of a
# recorded run to a TUM RGB-D folder and the import of a TUM RGB-D folder as an MRPT rawlog.
lightnav_add_module(studies
  SOURCES src/scenario_sections.cpp src/bench_runner.cpp src/mapping_route.cpp src/mapping_session.cpp src/mapping_drive.cpp src/exploration.cpp src/exploration_drive.cpp src/tum_export.cpp src/tum_import.cpp
  # vslam is public: tum_import.h takes the camera (vslam::RgbdCamera) to import with.
  PUBLIC_DEPS lightnav::rig lightnav::mapping lightnav::world lightnav::vslam
  PRIVATE_DEPS lightnav::nav lightnav::planning lightnav::render)
