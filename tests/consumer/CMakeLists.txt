# A tiny downstream project: uses crowdsight::predictor from an install tree via find_package.
cmake_minimum_required(VERSION 3.25)
project(crowdsight_consumer LANGUAGES CXX)
find_package(crowdsight 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE crowdsight::predictor)
