// Issue 11, "hostile input": each way the command line broke its promise
// (one line "coopdyn: error: ...", exit 2 for usage/config and 1 otherwise,
// no output file), typed as a user would type it.

#include <sys/stat.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <fstream>
#include <string>

#include "hostile_support.hpp"

using namespace coopdyn::clitest;

namespace {
void writeFile(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}
bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }
}  // namespace

TEST_CASE("1: SUNDIALS' own messages reach coopdyn's one line, not stderr", "[cli][hostile]") {
  const fs::path dir = freshDir("hostile_sundials");
  std::string err = refused(dir, "simulate --max_steps 1 --duration 0.5 --rate 10 --quiet", 1);
  CHECK(contains(err, "CV_TOO_MUCH_WORK"));
  CHECK(contains(err, "mxstep steps taken"));  // SUNDIALS' text, with its time
  err = refused(dir, "simulate --rtol 1e-16 --atol 1e-30 --duration 0.5 --rate 10 --quiet", 1);
  CHECK(contains(err, "CV_TOO_MUCH_ACC"));
  err = refused(dir, "simulate --method bdf --rtol 1e-16 --atol 1e-300 --duration 2 --rate 10 --quiet", 1);
  CHECK(contains(err, "CV_CONV_FAILURE"));
}
