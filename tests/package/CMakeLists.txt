# SPDX-License-Identifier: MIT
# A consumer of the installed pathctl package, as a user's firmware project
# would be: find_package, link pathctl::pathctl, run a control loop.
cmake_minimum_required(VERSION 3.16)
project(pathctl_consumer LANGUAGES CXX)

find_package(pathctl 0.1 CONFIG REQUIRED OPTIONAL_COMPONENTS tune mujoco)

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE pathctl::pathctl)
target_compile_options(consumer PRIVATE -Wall -Wextra -Werror -fno-exceptions -fno-rtti)

# The tuner component, when the package has it (NLopt installed).
if(pathctl_tune_FOUND)
  add_executable(consumer_tune tune_main.cpp)
  target_link_libraries(consumer_tune PRIVATE pathctl::tune)
  target_compile_options(consumer_tune PRIVATE -Wall -Wextra -Werror)
else()
  message(WARNING "pathctl consumer: the tune component was not found (NLopt, Debian libnlopt-cxx-dev): "
                  "consumer_tune is skipped")
endif()

# The physics plant component, when the package has it (MuJoCo installed).
if(pathctl_mujoco_FOUND)
  add_executable(consumer_mujoco mujoco_main.cpp)
  target_link_libraries(consumer_mujoco PRIVATE pathctl::mujoco)
  target_compile_options(consumer_mujoco PRIVATE -Wall -Wextra -Werror)
else()
  message(WARNING "pathctl consumer: the mujoco component was not found (MuJoCo, Debian libmujoco-dev): "
                  "consumer_mujoco is skipped")
endif()
