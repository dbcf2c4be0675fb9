# Warnings as errors for our own code only; generated code (fastddsgen) is compiled without them.
function(coopnav_target_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Werror
                                           -Wno-error=deprecated-declarations)
endfunction()

# A library or executable of ours: C++20, warnings as errors, include root at the repo top so
# includes read "planner/band.h".
function(coopnav_common_settings target)
  coopnav_target_warnings(${target})
  target_compile_features(${target} PUBLIC cxx_std_20)
endfunction()
