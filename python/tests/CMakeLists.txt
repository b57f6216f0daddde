# The Python module's tests: pytest under Debian's python3, one ctest test per file so that
# `ctest -R python` selects them and a failure names its file. PYTHONPATH points at the build's
# package; pytest's exit 5 (no test collected) fails like any other non-zero exit.
set(ZMPKIT_PYTHON_TESTS
  cli_equality  # series.csv, events.csv, intervals.csv, metrics.json against the module, per sample trial and settings
  model  # load_model: masses, CoM against the link poses, errors with lines
  trial  # import_trial against `zmpkit info --json`; channels as views
  errors  # exceptions with every diagnostic (the broken corpus), warnings, refused settings
  lifetime  # arrays outliving their Analysis and Trial; read-only views
  threads  # analyses in threads at once
  docs_example  # docs/python.md's worked example, run as written
  figures  # the 2-D figure set against zmpkit figures' files, byte for byte; Figure's PNG for notebooks
  report  # batch reports: the CLI's metrics tables, progress per trial, results the CLI reuses
  stubs  # the .pyi name every class, function and member; everything has a docstring
  derivatives  # lowpass_hz="auto" and derivatives= against the CLI
  install  # cmake --install into a scratch prefix, imported from there by a clean python3
)
foreach(name IN LISTS ZMPKIT_PYTHON_TESTS)
  add_test(NAME python_${name}
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider -rs ${CMAKE_CURRENT_SOURCE_DIR}/test_${name}.py
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(python_${name} PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR}/..;ZMPKIT_CLI=$<TARGET_FILE:zmpkit_cli>;ZMPKIT_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1;ZMPKIT_BUILD_DIR=${PROJECT_BINARY_DIR};ZMPKIT_CMAKE=${CMAKE_COMMAND}"
    LABELS python)
endforeach()
