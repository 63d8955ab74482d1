// First of the two units of the ODR test (see odr_b.cpp).
#include "all_headers.hpp"

int odr_b();

int main() { return odr_b() == 0 ? 0 : 1; }
