# A project outside fxrt using its installed package, as the README shows.
cmake_minimum_required(VERSION 3.25)
project(fxrt_consumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(fxrt REQUIRED)

add_executable(fxrt_consumer main.cpp)
target_link_libraries(fxrt_consumer PRIVATE fxrt::fxrt)

# Golden-image tests of the consumer's own effects through the installed fxrt (fxrt::cli):
# one CTest test per manifest case, as the README's CI section shows. failing.json's one case
# must fail (run_install_test.cmake checks ctest reports it), so a broken setup cannot pass.
enable_testing()
fxrt_add_effect_tests(MANIFEST effects/manifest.json PREFIX consumer LABELS effects)
fxrt_add_effect_tests(MANIFEST effects/failing.json LABELS effects-failing)
