# zmpkit_reports: batch reports over many trials (`zmpkit report`, issue #8). Depends on
# zmpkit::core and zmpkit::render, never the reverse; never prints, exits or opens a window.
find_package(yaml-cpp REQUIRED)  # batch files (libyaml-cpp-dev, already the manifests' parser)
find_package(Threads REQUIRED)   # the trials' jobs run in parallel

add_library(zmpkit_reports STATIC
  batch.cpp           # batch files: trials, analysis settings, gates (yaml-cpp, errors with file:line)
  content_hash.cpp    # FNV-1a of inputs and settings (incremental runs)
  shard.cpp           # --shard i/N
  html.cpp            # EscapeHtml, SafeFileStem
  trial_result.cpp    # result.json of one trial
  trial_metrics.cpp   # a trial's metrics, tables and step curves from its analysis
  trial_job.cpp       # import, analyse, figures, result.json (or reuse)
  run_batch.cpp       # the thread pool
  gates.cpp           # quality gates
  pages.cpp           # index.html and the trial pages
  cross_page.cpp      # cross.html
  cross_figures.cpp   # histograms and step-normalized curves as Figures
  metrics_tables.cpp  # metrics.csv, metrics.json
  report.cpp          # AssembleReport: results -> site (one run and merged shards alike)
)
add_library(zmpkit::reports ALIAS zmpkit_reports)
set_target_properties(zmpkit_reports PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(zmpkit_reports PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(zmpkit_reports
  PUBLIC zmpkit::core zmpkit::render zmpkit_build_flags
  PRIVATE yaml-cpp nlohmann_json::nlohmann_json fmt::fmt Threads::Threads)
