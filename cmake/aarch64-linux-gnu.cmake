# Cross-compiling for 64-bit Arm on Debian (the arm64 preset, scripts/test-arm64): Debian's cross
# compiler (g++-aarch64-linux-gnu) and its arm64 libraries installed beside the host's through
# multiarch (dpkg --add-architecture arm64), so no sysroot: the compiler finds their headers and
# libraries under /usr/include/aarch64-linux-gnu and /usr/lib/aarch64-linux-gnu by itself.
# The programs built run under qemu-user, for the tests, the test discovery and the man page.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(CMAKE_C_COMPILER aarch64-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER aarch64-linux-gnu-g++)
# Where find_library and find_package look under /usr: lib/aarch64-linux-gnu, never the host's
# lib/x86_64-linux-gnu.
set(CMAKE_LIBRARY_ARCHITECTURE aarch64-linux-gnu)
# GCC fuses a * b + c into one rounding on arm64 (FMA) by default, x86-64 does not: so the
# triangle rasterizer's edge tests round as on x86, and a pixel on an edge shared by two
# triangles is drawn by exactly one of them on both (MeshRender tests saw cracks without it).
set(CMAKE_CXX_FLAGS_INIT "-ffp-contract=off")

find_program(DONUT_QEMU_AARCH64 qemu-aarch64)
if(DONUT_QEMU_AARCH64)
  # It runs them with the multiarch loader and libraries (/lib/ld-linux-aarch64.so.1,
  # /lib/aarch64-linux-gnu), as an arm64 Debian would; not with the cross compiler's copies in
  # /usr/aarch64-linux-gnu (qemu-aarch64 -L), whose loader need not match the multiarch libc.
  set(CMAKE_CROSSCOMPILING_EMULATOR "${DONUT_QEMU_AARCH64}")
endif()
