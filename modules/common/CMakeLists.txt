lightnav_add_module(common
  SOURCES src/text.cpp src/config.cpp src/geometry.cpp src/random.cpp src/json_writer.cpp
          src/csv_writer.cpp src/csv_reader.cpp src/atomic_file.cpp src/interrupt.cpp
  PRIVATE_DEPS mrpt::config)
