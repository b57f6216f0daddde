# io/: importers, the trial manifest and the export. Sources join zmpkit_core (one library).
# yaml-cpp (libyaml-cpp-dev) reads trial manifests; fast_float (libfast-float-dev) parses numbers.
find_package(yaml-cpp REQUIRED)
find_package(FastFloat REQUIRED)
# libzstd (libzstd-dev) and liblz4 (liblz4-dev) decompress MCAP chunks (bag/chunk_decompress.cpp).
find_package(PkgConfig REQUIRED)
pkg_check_modules(zstd REQUIRED IMPORTED_TARGET libzstd)
pkg_check_modules(lz4 REQUIRED IMPORTED_TARGET liblz4)
# libhdf5 (libhdf5-dev, its C library only) reads MATLAB v7.3 MAT-files (hdf5/, mat_importer.cpp).
pkg_check_modules(hdf5 REQUIRED IMPORTED_TARGET hdf5)

target_sources(zmpkit_core PRIVATE
  assemble.cpp
  bag_info.cpp  # zmpkit info on a ROS bag: topics, types, counts, rates, decodability
  # bag/: ROS bags (MCAP container now), the container-neutral bag API, message decoding
  bag/cdr_decoder.cpp
  bag/chunk_decompress.cpp
  bag/crc32.cpp
  bag/file_bytes.cpp
  bag/mcap_bag.cpp
  bag/mcap_reader.cpp
  bag/mcap_records.cpp
  bag/ros2msg.cpp
  delimited_importer.cpp
  export.cpp
  finish.cpp
  hrpsys_datalogger_importer.cpp
  hrpsys_seqplay_importer.cpp
  import_report.cpp
  import_report_json.cpp  # zmpkit info --json and Trial.report: one document
  yaml_checker.cpp  # YAML sections: errors at their line, strict keys (manifests, datasets:)
  line_reader.cpp
  manifest.cpp
  manifest_importer.cpp
  manifest_keys.cpp
  missing_joints.cpp
  vector_components.cpp
  model_bundle.cpp  # export --with-model: the model's files copied beside the trial
  openhrp_log_importer.cpp
  registry.cpp
  # C3D: c3d/ the binary reader (header, parameters, data) and force plates; c3d_importer the mapping
  c3d/data.cpp
  c3d/force_plates.cpp
  c3d/header.cpp
  c3d/parameters.cpp
  c3d_importer.cpp
  # Eurobench humanoid trial folders: robot.yaml, gaitEvents.yaml, the base's Euler rates; the mapping
  eurobench/euler_rates.cpp
  eurobench/gait_events.cpp
  eurobench/robot_config.cpp
  eurobench_importer.cpp
  # MATLAB v7.3 (HDF5): hdf5/ the access layer, MATLAB arrays, the YARP logger layout, the manifest's datasets:
  hdf5/hdf5_file.cpp
  hdf5/mat_arrays.cpp
  hdf5/mat_datasets.cpp
  hdf5/yarp_logger_layout.cpp
  mat_importer.cpp
  table_stream.cpp
  text_table.cpp
)
target_link_libraries(zmpkit_core PRIVATE yaml-cpp FastFloat::fast_float PkgConfig::zstd PkgConfig::lz4 PkgConfig::hdf5)
