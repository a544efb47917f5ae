# A plugin project of its own, outside the VertiSim++ tree: all it needs is the installed SDK.
cmake_minimum_required(VERSION 3.25)
project(external_gust_wind LANGUAGES CXX)

find_package(vertisim 0.1 REQUIRED)
vertisim_add_plugin(external_gust_wind SOURCES gust_wind.cpp)
