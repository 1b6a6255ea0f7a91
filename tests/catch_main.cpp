// The Catch2 main of every test executable: the Catch2 session, and the skip status of
// skip.hpp (exit kSkipReturnCode when a test case was skipped and none failed).
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include "skip.hpp"

namespace {
bool g_skipped = false;
}  // namespace

void stringnet::test::mark_skipped() { g_skipped = true; }

int main(int argc, char* argv[]) {
  const int failed = Catch::Session().run(argc, argv);
  if (failed == 0 && g_skipped) return stringnet::test::kSkipReturnCode;
  return failed;
}
