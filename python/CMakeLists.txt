# The Python module `zmpkit` (issue #22): pybind11 bindings over zmpkit::core (src/), the package
# around them (zmpkit/), pytest tests run by ctest (tests/). Built when Debian's pybind11 and the
# Python development files are found; skipped with a message otherwise. docs/python.md tells how to use it.

if(ZMPKIT_SANITIZE)
  # An ASan-built extension cannot load into an uninstrumented python3 without LD_PRELOAD tricks.
  message(STATUS "zmpkit Python module: skipped in sanitizer builds")
  return()
endif()

# Debian's interpreter, not a pyenv one earlier on PATH: its numpy, pytest and matplotlib are the packages setup.sh installs.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  find_package(pybind11 2.10 CONFIG QUIET)
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "zmpkit Python module: skipped (needs python3-dev and pybind11-dev, and python3-numpy to run: scripts/setup.sh --tests)")
  return()
endif()
message(STATUS "zmpkit Python module: for ${Python3_EXECUTABLE} (Python ${Python3_VERSION}, pybind11 ${pybind11_VERSION})")

# The package folder in the build tree: PYTHONPATH=build/release/python imports it.
set(ZMPKIT_PYTHON_PACKAGE_DIR ${CMAKE_CURRENT_BINARY_DIR}/zmpkit)
# NO_EXTRAS: no -flto and no strip in Release builds (the release preset's type): the module is thin
# bindings over libzmpkit_core, where the work is, and LTO only made its link serial and slow.
pybind11_add_module(zmpkit_python MODULE NO_EXTRAS
  src/module.cpp  # the module, ZmpkitError, ZmpkitWarning
  src/arrays.cpp  # numpy views that keep their owner alive
  src/diagnostics.cpp  # Diagnostic; errors raised, warnings to Python's warnings
  src/model.cpp  # load_model, Model
  src/trial.cpp  # import_trial, Trial, Channel
  src/analysis.cpp  # analyze, Analysis
  src/figures.cpp  # figures, Figure (zmpkit::render)
  src/report.cpp  # report (zmpkit::reports)
)
set_target_properties(zmpkit_python PROPERTIES
  OUTPUT_NAME _zmpkit
  LIBRARY_OUTPUT_DIRECTORY ${ZMPKIT_PYTHON_PACKAGE_DIR})
target_link_libraries(zmpkit_python PRIVATE zmpkit::core zmpkit::render zmpkit::reports zmpkit_build_flags)
# The CLI's version: reports made from Python and from `zmpkit report` reuse each other's results.
target_compile_definitions(zmpkit_python PRIVATE ZMPKIT_VERSION="${PROJECT_VERSION}")

# The pure-Python part of the package, copied beside the extension whenever one of them changes.
set(ZMPKIT_PYTHON_FILES __init__.py __init__.pyi _zmpkit.pyi py.typed)
set(zmpkit_python_copies)
foreach(file IN LISTS ZMPKIT_PYTHON_FILES)
  add_custom_command(OUTPUT ${ZMPKIT_PYTHON_PACKAGE_DIR}/${file}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/zmpkit/${file} ${ZMPKIT_PYTHON_PACKAGE_DIR}/${file}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/zmpkit/${file})
  list(APPEND zmpkit_python_copies ${ZMPKIT_PYTHON_PACKAGE_DIR}/${file})
endforeach()
add_custom_target(zmpkit_python_files ALL DEPENDS ${zmpkit_python_copies})
add_dependencies(zmpkit_python zmpkit_python_files)

# Installed where Debian's python3 looks: PREFIX/lib/python3.X/dist-packages (on sys.path for the
# prefixes /usr/local and /usr; for another prefix, PYTHONPATH names it, docs/python.md).
set(ZMPKIT_PYTHON_INSTALL_DIR "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where cmake --install puts the zmpkit Python package, relative to the prefix")
file(RELATIVE_PATH zmpkit_python_to_libdir ${CMAKE_INSTALL_PREFIX}/${ZMPKIT_PYTHON_INSTALL_DIR}/zmpkit
     ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR})
set_target_properties(zmpkit_python PROPERTIES INSTALL_RPATH "$ORIGIN/${zmpkit_python_to_libdir}")
install(TARGETS zmpkit_python LIBRARY DESTINATION ${ZMPKIT_PYTHON_INSTALL_DIR}/zmpkit)
list(TRANSFORM ZMPKIT_PYTHON_FILES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/zmpkit/)
install(FILES ${ZMPKIT_PYTHON_FILES} DESTINATION ${ZMPKIT_PYTHON_INSTALL_DIR}/zmpkit)

if(ZMPKIT_BUILD_TESTS)
  add_subdirectory(tests)
endif()
