// The second reference of the start-up benchmark (bench_startup.cpp): a C++ program that does
// nothing but touch the C++ standard library, so that it loads libstdc++, libm and libgcc_s as
// every C++ program using the standard library does (the plain empty program loads libc only).
#include <iostream>

int main() {
  std::cout.flush();
}
