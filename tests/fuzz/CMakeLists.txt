# libFuzzer targets (scripts/fuzz TARGET SECONDS builds them in build-fuzz/ with clang): the
# scenario loader with its validation, and the input parsers of `cluster` and `assign`. Each
# feeds the input to the parser; bad input must come back as an InputError, anything else
# (another exception, a sanitizer report, a leak, a hang) is a finding.
foreach(target scenario points_csv assign_problem)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE stringnet::sandbox)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  stringnet_warnings(fuzz_${target})
endforeach()
