# A project outside veridem that uses the installed veridem_golden package
# (golden/cpp/README.md): find_package, link, read, check.
cmake_minimum_required(VERSION 3.20)
project(veridem_golden_consumer LANGUAGES C CXX)  # C: FindHDF5 needs it

find_package(veridem_golden 0.1 REQUIRED)

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE veridem_golden::veridem_golden)
