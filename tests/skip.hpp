#pragma once
// A test case that cannot run here (a build without OSMesa, no ffmpeg on PATH) says why and is
// reported by ctest as skipped, not passed: the Catch2 main (catch_main.cpp) then exits with
// kSkipReturnCode, the SKIP_RETURN_CODE of every discovered test (tests/CMakeLists.txt). ctest
// runs one test case per process, so the code marks exactly that case.
#include <catch2/catch.hpp>

namespace stringnet::test {

inline constexpr int kSkipReturnCode = 77;

/// Marks the running test case as skipped; STRINGNET_SKIP calls it and returns.
void mark_skipped();

}  // namespace stringnet::test

#define STRINGNET_SKIP(why)            \
  do {                                 \
    WARN("skipped: " << (why));        \
    ::stringnet::test::mark_skipped(); \
    return;                            \
  } while (false)
