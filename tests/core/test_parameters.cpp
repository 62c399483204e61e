// Parameters: the documented defaults, cast, and one named error for each
// kind of non-physical input.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <string>

#include "coopdyn/core/parameters.hpp"

using coopdyn::Parameters;
using coopdyn::ParameterError;

namespace {

// Runs validate() and returns the field named by the error ("" if none).
std::string rejectedField(const Parameters& p) {
  try {
    p.validate();
  } catch (const ParameterError& e) {
    return e.field();
  }
  return "";
}

}  // namespace

TEST_CASE("defaults are the documented set of docs/model.md and are valid", "[parameters]") {
  const Parameters p = Parameters::defaults();
  CHECK(p.m0 == 10.0);
  CHECK(p.l == 1.5);
  CHECK(p.I0z == Approx(1.875).epsilon(1e-15));
  CHECK(p.m1 == 9.0);
  CHECK(p.Iz1 == 0.23);
  CHECK(p.m11 == 0.5);
  CHECK(p.r == 0.0825);
  CHECK(p.Iz11 == Approx(0.5 * 0.0825 * 0.0825 / 2).epsilon(1e-15));
  CHECK(p.Ix11 == Approx(0.5 * 0.0825 * 0.0825 / 4).epsilon(1e-15));
  CHECK(p.l1 == 0.165);
  CHECK(p.l2 == 0.05);
  // Static load: each robot carries half the beam, its frame and two wheels.
  const double load = 9.80665 * (5.0 + 9.0 + 1.0) / 2.0;
  for (int i = 0; i < 4; ++i) {
    CHECK(p.f(i) == 0.001);
    CHECK(p.N(i) == Approx(load).epsilon(1e-15));
  }
  CHECK_NOTHROW(p.validate());
}

TEST_CASE("static wheel loads follow the masses when re-derived", "[parameters]") {
  Parameters p = Parameters::defaults();
  p.m0 = 20.0;
  p.setStaticWheelLoads(10.0);
  CHECK(p.N(2) == Approx(10.0 * (10.0 + 9.0 + 1.0) / 2.0).epsilon(1e-15));
}

TEST_CASE("cast to float keeps every field", "[parameters]") {
  const Parameters p = Parameters::defaults();
  const coopdyn::ParametersF pf = p.cast<float>();
  CHECK(pf.l2 == Approx(0.05f));
  CHECK(pf.r == Approx(0.0825f));
  CHECK(pf.N(3) == Approx(static_cast<float>(p.N(3))));
  CHECK(pf.f(1) == Approx(0.001f));
  CHECK_NOTHROW(pf.validate());
}

TEST_CASE("each non-physical parameter is rejected with its name", "[parameters][validation]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  struct Case {
    const char* field;
    double Parameters::*member;
    double value;
  };
  const Case cases[] = {
      {"r", &Parameters::r, 0.0},        {"r", &Parameters::r, -0.1},
      {"l", &Parameters::l, 0.0},        {"l1", &Parameters::l1, -1e-3},
      {"m0", &Parameters::m0, -1.0},     {"m1", &Parameters::m1, -0.5},
      {"m11", &Parameters::m11, -0.1},   {"I0z", &Parameters::I0z, -1.0},
      {"Iz1", &Parameters::Iz1, -1e-9},  {"Iz11", &Parameters::Iz11, 0.0},
      {"Ix11", &Parameters::Ix11, -1.0}, {"l2", &Parameters::l2, nan},
      {"m0", &Parameters::m0, nan},      {"r", &Parameters::r, inf},
      {"I0z", &Parameters::I0z, -inf},
  };
  for (const Case& c : cases) {
    Parameters p = Parameters::defaults();
    p.*(c.member) = c.value;
    INFO(c.field << " = " << c.value);
    CHECK(rejectedField(p) == c.field);
  }
}

TEST_CASE("bad wheel loads and lever arms are rejected with the wheel's name", "[parameters][validation]") {
  Parameters p = Parameters::defaults();
  p.f(1) = -0.001;
  CHECK(rejectedField(p) == "f_21");
  p = Parameters::defaults();
  p.N(3) = std::numeric_limits<double>::quiet_NaN();
  CHECK(rejectedField(p) == "N_22");
}

TEST_CASE("a zero total mass is rejected", "[parameters][validation]") {
  Parameters p = Parameters::defaults();
  p.m0 = p.m1 = p.m11 = 0.0;
  CHECK(rejectedField(p) == "m0 + 2 m1 + 4 m11");
}

TEST_CASE("the error message names the field and its value", "[parameters][validation]") {
  Parameters p = Parameters::defaults();
  p.l1 = -0.25;
  try {
    p.validate();
    FAIL("validate() accepted l1 = -0.25");
  } catch (const ParameterError& e) {
    const std::string what = e.what();
    CHECK(what.find("l1") != std::string::npos);
    CHECK(what.find("-0.25") != std::string::npos);
  }
}
