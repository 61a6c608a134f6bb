# A C++ application that uses an installed CenterlineVote, as a user's would.
# .ci/run builds it against `cmake --install` of the main project.
cmake_minimum_required(VERSION 3.16)
project(CenterlineVoteConsumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)

find_package(CenterlineVote 0.1 REQUIRED)

add_executable(centerline_of centerline_of.cxx)
target_link_libraries(centerline_of PRIVATE CenterlineVote::Filters)
