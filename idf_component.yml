# ESP-IDF component manager manifest of fxr -- NOT BUILT HERE (no ESP-IDF on
# the machine that tests fxr).  The component's CMake code is
# ports/esp-idf/component.cmake, included by the top-level CMakeLists.txt
# under ESP-IDF.  docs/integration.md shows the lines a project adds.
version: "0.1.0"
description: "fxr: freestanding C99 fixed-point 3D rendering core (integer only, no libc, no heap), band rendering for SPI panels"
dependencies:
  idf: ">=4.4"
files:
  exclude:
    - "build/**"
    - "out/**"
    - "docs/img/**"
    - "examples/data/**"
    - "fuzz/**"
    - "host_tests/**"
