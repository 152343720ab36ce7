// The reference of the start-up benchmark (bench_startup.cpp): a C++ program that does nothing,
// built by CMake with the project's flags.
int main() {}
