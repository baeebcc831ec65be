// Prints the name of every solve mode, one a line, in solve_modes() order: the list the shell
// and CTest-side tests loop over, so a new mode is tested wherever modes are.
#include <cstdio>

#include "drape/plan.h"

int main() {
    for (drape::SolveMode m : drape::solve_modes()) std::printf("%s\n", drape::to_string(m));
    return 0;
}
