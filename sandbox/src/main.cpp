// stringnet: the command line (SPEC "The command line").
#include <iostream>

int main() {
  std::cerr << "stringnet: not built yet\n";
  return 1;
}
