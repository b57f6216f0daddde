# Helpers shared by every zmpkit target: warnings and (optionally) sanitizers are usage
# requirements of an INTERFACE target, never directory-wide flags.
add_library(zmpkit_build_flags INTERFACE)
target_compile_features(zmpkit_build_flags INTERFACE cxx_std_20)
target_compile_options(zmpkit_build_flags INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor>)
if(ZMPKIT_SANITIZE)
  target_compile_options(zmpkit_build_flags INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(zmpkit_build_flags INTERFACE -fsanitize=address,undefined)
endif()
