# libFuzzer targets (TASKGRASP_FUZZ=ON; needs clang, in a build directory of its own):
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DTASKGRASP_FUZZ=ON && ninja -C build-fuzz spec_fuzzer
# or simply fuzz/run.sh [seconds]. The grammar sources are compiled a second time, instrumented
# (coverage, ASan, UBSan), into taskgrasp_grammar_fuzz, so the regular targets stay untouched.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "TASKGRASP_FUZZ needs clang (libFuzzer): configure a separate build directory with "
                      "CC=clang CXX=clang++, e.g. via fuzz/run.sh")
endif()

set(TASKGRASP_FUZZ_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)

# The grammar links these privately; imported targets found in grammar/ are not visible here.
find_package(OpenSSL REQUIRED)

get_target_property(_grammar_dir taskgrasp_grammar SOURCE_DIR)
get_target_property(_grammar_sources taskgrasp_grammar SOURCES)
get_target_property(_grammar_libs taskgrasp_grammar LINK_LIBRARIES)
list(TRANSFORM _grammar_sources PREPEND "${_grammar_dir}/")
add_library(taskgrasp_grammar_fuzz STATIC ${_grammar_sources})
target_include_directories(taskgrasp_grammar_fuzz PUBLIC ${_grammar_dir}/include)
target_link_libraries(taskgrasp_grammar_fuzz PUBLIC ${_grammar_libs})
target_compile_options(taskgrasp_grammar_fuzz PRIVATE ${TASKGRASP_FUZZ_FLAGS} -fsanitize=fuzzer-no-link)

add_executable(spec_fuzzer spec_fuzzer.cpp)
target_link_libraries(spec_fuzzer PRIVATE taskgrasp_grammar_fuzz)
target_compile_definitions(spec_fuzzer PRIVATE TASKGRASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(spec_fuzzer PRIVATE ${TASKGRASP_FUZZ_FLAGS} -fsanitize=fuzzer)
target_link_options(spec_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
