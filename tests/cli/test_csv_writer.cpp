// The shared output code of the command line: "%.17g" formatting and files
// that appear whole or not at all.

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <random>
#include <stdexcept>

#include "csv_writer.hpp"

namespace fs = std::filesystem;
using coopdyn::cli::AtomicFile;
using coopdyn::cli::CsvWriter;
using coopdyn::cli::formatDouble;

TEST_CASE("CSV numbers are formatted exactly as printf's %.17g and read back to the same double", "[csv]") {
  std::mt19937_64 rng(20211204u);
  std::uniform_int_distribution<unsigned long long> bits;
  std::uniform_real_distribution<double> plain(-100.0, 100.0);
  const double specials[] = {0.0, -0.0, 1.0, 0.1, 1e-5, 1e-4, 1e16, 1e17, 5e-324, 1.7976931348623157e308,
                             0.4};
  const auto check = [](double x) {
    char ref[64];
    std::snprintf(ref, sizeof ref, "%.17g", x);
    const std::string s = formatDouble(x);
    REQUIRE(s == ref);
    const double back = std::strtod(s.c_str(), nullptr);
    REQUIRE(std::memcmp(&x, &back, sizeof x) == 0);  // bit for bit, so -0 stays -0
  };
  for (double x : specials) check(x);
  for (int i = 0; i < 100000; ++i) {
    unsigned long long b = bits(rng);
    double x;
    std::memcpy(&x, &b, sizeof x);
    if (std::isfinite(x)) check(x);
    check(plain(rng));
  }
}

TEST_CASE("an atomic file appears only on commit, and not at all without it", "[csv]") {
  const fs::path dir = fs::path(COOPDYN_CLI_WORKDIR) / "atomic";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string path = (dir / "out.csv").string();
  {
    CsvWriter csv(path, {"a", "b"});
    csv.row({1.0, 2.5});
    CHECK(!fs::exists(path));
    CHECK_THROWS_AS(csv.row({1.0}), std::logic_error);
  }  // destroyed without commit: nothing left
  CHECK(fs::is_empty(dir));
  {
    CsvWriter csv(path, {"a", "b"});
    csv.row({1.0, 2.5});
    csv.row({-0.0, 0.1});
    csv.commit();
  }
  std::FILE* f = std::fopen(path.c_str(), "rb");
  REQUIRE(f != nullptr);
  char buf[128] = {0};
  const std::size_t n = std::fread(buf, 1, sizeof buf - 1, f);
  std::fclose(f);
  CHECK(std::string(buf, n) == "a,b\n1,2.5\n-0,0.10000000000000001\n");
  CHECK(std::distance(fs::directory_iterator(dir), fs::directory_iterator()) == 1);
  CHECK_THROWS_AS(AtomicFile((dir / "missing" / "x.csv").string()), coopdyn::cli::OutputError);
}
