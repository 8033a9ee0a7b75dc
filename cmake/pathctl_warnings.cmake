# SPDX-License-Identifier: MIT
# Warning and sanitizer settings for pathctl's own tests, benchmarks and
# examples (never imposed on consumers of the installed package).
add_library(pathctl_warnings INTERFACE)
target_compile_options(pathctl_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wconversion -Wshadow)
if(PATHCTL_WERROR)
  target_compile_options(pathctl_warnings INTERFACE -Werror)
endif()
# Eigen's own headers are not ours to fix: include them as system headers.
get_target_property(_eigen_inc Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
target_include_directories(pathctl_warnings SYSTEM INTERFACE ${_eigen_inc})

add_library(pathctl_sanitize INTERFACE)
if(PATHCTL_SANITIZE)
  target_compile_options(pathctl_sanitize INTERFACE
    -fsanitize=${PATHCTL_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  target_link_options(pathctl_sanitize INTERFACE -fsanitize=${PATHCTL_SANITIZE})
endif()
