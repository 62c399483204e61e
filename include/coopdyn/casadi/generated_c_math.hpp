#pragma once
/// @file generated_c_math.hpp
/// @brief sin, cos and tanh for CasADi's generated C, written into the C file:
/// the C library's are calls the compiler cannot merge or inline, and with them
/// they took about 40 % of the generated f, A and B's time (four angles, four
/// tanh).
///
/// - coopdyn_sin(x), coopdyn_cos(x): core/sin_cos.hpp's table and polynomial
///   (its constants printed from that header), inlined; the sine and cosine
///   of one angle share the reduction and the series once the compiler sees
///   both. Beyond |x| = 4.9e4 rad, and for NaN or infinities, the C library's
///   sin and cos.
/// - coopdyn_tanh(x): an odd Taylor polynomial to x^11 for |x| < 1/16
///   (relative error below 1e-16), (1 - e) / (1 + e) with e = exp(-2|x|)
///   by the C library up to |x| = 22 (a few ulp), +-1 beyond; the C
///   library's tanh goes through expm1, a longer path.
///
/// tests/casadi/test_generated_c.cpp compares the generated functions with
/// the models' double closed forms and linearizeDynamics().

#include <cstdio>
#include <regex>
#include <stdexcept>
#include <string>

#include "coopdyn/core/sin_cos.hpp"

namespace coopdyn {
namespace casadi_export {

/// The C definitions of coopdyn_sin, coopdyn_cos and coopdyn_tanh (static
/// inline, C99; needs <math.h>).
inline std::string generatedCMath() {
  const auto number = [](double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.17g", v);
    return std::string(text);
  };
  std::string table;
  for (int k = 0; k < 128; ++k) table += (k % 4 == 0 ? "\n  " : " ") + number(detail::kSinTable[k]) + ",";
  return "\n/* sin, cos and tanh inlined (coopdyn/casadi/generated_c_math.hpp) */\n"
         "static const double coopdyn_sin_table[128] = {" +
         table +
         "\n};\n"
         "/* sin and cos of x = n h + r, h = 2 pi/128, |r| <= h/2, |x| <= " +
         number(detail::kLimit) +
         " */\n"
         "static inline void coopdyn_sin_cos_table(double x, double* s, double* c) {\n"
         "  const double n = (x * " +
         number(detail::kInverseStep) + " + " + number(detail::kRound) + ") - " + number(detail::kRound) +
         ";\n"
         "  const double r = (x - n * " +
         number(detail::kP1) + ") - (n * " + number(detail::kP2) + " + n * " + number(detail::kP3) +
         ");\n"
         "  const unsigned k = (unsigned)(int)n;\n"
         "  const double sn = coopdyn_sin_table[k & 127u], cn = coopdyn_sin_table[(k + 32u) & 127u];\n"
         "  const double z = r * r, z2 = z * z;\n"
         "  const double sp = (-1.0 / 6.0 + z * (1.0 / 120.0)) + z2 * (-1.0 / 5040.0);\n"
         "  const double sr = r + (r * z) * sp;\n"
         "  const double cm = (z * -0.5 + z2 * (1.0 / 24.0)) + z2 * (z * (-1.0 / 720.0) + z2 * (1.0 / "
         "40320.0));\n"
         "  *s = sn + (sn * cm + cn * sr);\n"
         "  *c = cn + (cn * cm - sn * sr);\n"
         "}\n"
         /* The table's path runs on every argument (0 for one out of its range),
            without a branch, so that a sine and a cosine of one angle share it. */
         "static inline double coopdyn_sin(double x) {\n"
         "  const int in_range = fabs(x) <= " +
         number(detail::kLimit) +
         ";\n"
         "  double s, c;\n"
         "  coopdyn_sin_cos_table(in_range ? x : 0.0, &s, &c);\n"
         "  return in_range ? s : sin(x);\n"
         "}\n"
         "static inline double coopdyn_cos(double x) {\n"
         "  const int in_range = fabs(x) <= " +
         number(detail::kLimit) +
         ";\n"
         "  double s, c;\n"
         "  coopdyn_sin_cos_table(in_range ? x : 0.0, &s, &c);\n"
         "  return in_range ? c : cos(x);\n"
         "}\n"
         /* Beyond |x| = 22 (a wheel turning at 22 widths), 1 without exp: a branch
            that goes the same way while a wheel turns. Below, the series and exp's
            quotient both run and one is selected, without a branch: near rest the
            speeds cross 1/16 as often as not, and a branch's cost in the generated
            function depended on the code's layout. The C library's exp is a short,
            table-driven path; a Taylor series of exp inlined here measured slower
            (a longer dependency chain). */
         "static inline double coopdyn_tanh(double x) {\n"
         "  const double a = fabs(x), z = x * x;\n"
         "  const double small = a + a * z * (-1.0 / 3.0 + z * (2.0 / 15.0 + z * (-17.0 / 315.0 +\n"
         "      z * (62.0 / 2835.0 + z * (-1382.0 / 155925.0 + z * (21844.0 / 6081075.0))))));\n"
         "  if (a > 22.0) return copysign(1.0, x);\n"
         "  const double e = exp(-2.0 * a);\n"
         "  const double large = (1.0 - e) / (1.0 + e);\n"
         "  return copysign(a < 0.0625 ? small : large, x); /* tanh(-0) = -0 */\n"
         "}\n";
}

/// code (CasADi's generated C) with generatedCMath() after its
/// `#include <math.h>` and its calls of sin, cos and tanh made to
/// coopdyn_sin, coopdyn_cos and coopdyn_tanh.
/// @throws std::runtime_error when code includes no <math.h>
inline std::string withGeneratedCMath(const std::string& code) {
  const std::string include = "#include <math.h>\n";
  const std::size_t at = code.find(include);
  if (at == std::string::npos) throw std::runtime_error("generated C without #include <math.h>");
  const std::size_t end = at + include.size();
  static const std::regex call(R"(\b(sin|cos|tanh)\()");
  return code.substr(0, end) + generatedCMath() + std::regex_replace(code.substr(end), call, "coopdyn_$1(");
}

}  // namespace casadi_export
}  // namespace coopdyn
