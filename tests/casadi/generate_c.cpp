// Writes the generated C of every registered model's functions
// (tests/casadi/test_generated_c.cpp and bench/bench_linearization.cpp compile and
// call it): generate_c <directory> [<slot_stiffness> <slot_damping>] writes
// <directory>/<model>.c for each model, at the default parameters or with
// the slot's spring and damper given (N/m, N s/m), and <directory>/c_math.c,
// the generated C's sin, cos and tanh (coopdyn/casadi/generated_c_math.hpp)
// as coopdyn_generated_sin, _cos and _tanh.

#include <cstdlib>
#include <fstream>
#include <iostream>

#include "coopdyn/casadi/model_functions.hpp"

int main(int argc, char** argv) {
  if (argc != 2 && argc != 4) {
    std::cerr << "usage: generate_c <directory> [<slot_stiffness> <slot_damping>]\n";
    return 2;
  }
  coopdyn::Parameters p = coopdyn::Parameters::defaults();
  if (argc == 4) {
    p.slot_stiffness = std::strtod(argv[2], nullptr);
    p.slot_damping = std::strtod(argv[3], nullptr);
  }
  try {
    p.validate();
  } catch (const std::exception& e) {
    std::cerr << "generate_c: " << e.what() << "\n";
    return 2;
  }
  for (const std::string& name : coopdyn::modelNames()) {
    const auto all = coopdyn::casadi_export::modelFunctions(name, p);
    std::vector<casadi::Function> functions;
    for (const auto& entry : all) functions.push_back(entry.second);
    std::ofstream out(std::string(argv[1]) + "/" + name + ".c");
    out << coopdyn::casadi_export::generateC(functions, name);
    if (!out) {
      std::cerr << "generate_c: cannot write " << argv[1] << "/" << name << ".c\n";
      return 1;
    }
  }
  // The inlined sin, cos and tanh alone, for test_generated_c to compare with the C library's.
  std::ofstream math(std::string(argv[1]) + "/c_math.c");
  math << "#include <math.h>\n"
       << coopdyn::casadi_export::generatedCMath()
       << "double coopdyn_generated_sin(double x) { return coopdyn_sin(x); }\n"
          "double coopdyn_generated_cos(double x) { return coopdyn_cos(x); }\n"
          "double coopdyn_generated_tanh(double x) { return coopdyn_tanh(x); }\n";
  if (!math) {
    std::cerr << "generate_c: cannot write " << argv[1] << "/c_math.c\n";
    return 1;
  }
  return 0;
}
