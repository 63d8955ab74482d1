// Second unit of the ODR test: the same headers as odr_a.cpp, in another translation
// unit of the same executable.
#include "all_headers.hpp"

int odr_b() { return 0; }
