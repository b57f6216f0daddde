# io/: importers, the trial manifest and the export. Sources join zmpkit_core (one library).
# yaml-cpp (libyaml-cpp-dev) reads trial manifests; fast_float (libfast-float-dev) parses numbers.
find_package(yaml-cpp REQUIRED)
find_package(FastFloat REQUIRED)

target_sources(zmpkit_core PRIVATE
  assemble.cpp
  delimited_importer.cpp
  export.cpp
  finish.cpp
  hrpsys_datalogger_importer.cpp
  hrpsys_seqplay_importer.cpp
  import_report.cpp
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
  table_stream.cpp
  text_table.cpp
)
target_link_libraries(zmpkit_core PRIVATE yaml-cpp FastFloat::fast_float)
