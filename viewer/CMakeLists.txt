# zmpkit_viewer: the frame-by-frame viewer of one trial (`zmpkit view`, issue #7). The state, the
# keys, the navigation and the frame are pure (tested without a display); x11_window.cpp is the only
# code that opens a window (Xlib, libx11-dev), which lib/ never does.
find_package(X11 REQUIRED)

add_library(zmpkit_viewer STATIC
  navigation.cpp      # where the cursor can go: samples, contact events, flagged intervals, times
  viewer_state.cpp    # the state and the key table
  numbers_panel.cpp   # the numbers at the cursor
  frame_composer.cpp  # the whole frame as pixels (window and headless alike)
  x11_window.cpp      # the window
)
target_include_directories(zmpkit_viewer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(zmpkit_viewer PUBLIC zmpkit::core zmpkit::render PRIVATE PkgConfig::cairo fmt::fmt X11::X11)
set_target_properties(zmpkit_viewer PROPERTIES POSITION_INDEPENDENT_CODE ON)
