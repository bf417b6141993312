# A flight algorithm built out of tree against the installed vesvision flight SDK
# (docs/flight_api.md, "Build your own algorithm"):
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<vesvision install prefix> && cmake --build build
#   flight_node --algorithm build/libtemplate_algorithm.so
cmake_minimum_required(VERSION 3.16)
project(template_algorithm C)

find_package(vesflight 0.1 REQUIRED)
# A MODULE library (libtemplate_algorithm.so) with vesflight.h, C99 and -ffp-contract=off.
vesflight_add_algorithm(template_algorithm template_algorithm.c)
