#pragma once
// The floating-point types of the templated tests (TEMPLATE_TEST_CASE):
// double and float, or double alone in the sanitizer build
// (COOPDYN_TEST_DOUBLE_ONLY, set by CMake with COOPDYN_SANITIZE). The
// sanitizers look for memory errors and undefined behaviour; float runs the
// same fixed-size code paths as double, and its instantiations, instrumented,
// cost a quarter of test_paper_model.cpp's compile (45.7 s against 33.8 s)
// and a tenth of the whole sanitizer build's (900 s against 810 s of CPU).
// The Release build runs both, and its *_instantiation tests instantiate
// every template in float and an autodiff scalar (tests/CMakeLists.txt).

#ifdef COOPDYN_TEST_DOUBLE_ONLY
#define COOPDYN_TEST_FLOATS double
#else
#define COOPDYN_TEST_FLOATS double, float
#endif
