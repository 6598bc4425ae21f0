# A project outside the mssp tree that uses the installed package: find_package(mssp VERSION
# CONFIG) and mssp_add_program on an example program (translator_install_package builds and
# runs it, with Ninja and with Unix Makefiles).
cmake_minimum_required(VERSION 3.20)
project(mssp_package_consumer CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(mssp ${MSSP_REQUESTED_VERSION} REQUIRED CONFIG)
mssp_add_program(mandelbrot ${PROGRAM_SOURCE})
